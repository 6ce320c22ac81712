// A configuration check's refusal: a std::invalid_argument whose message names the field.
#pragma once

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

namespace ahcsim {

// build() (constructing from a bad configuration) throws std::invalid_argument naming `field`.
template <typename Build>
void ExpectRefusedNaming(Build build, const std::string& field) {
  try {
    build();
    ADD_FAILURE() << "accepted a bad " << field;
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
  }
}

}  // namespace ahcsim
