// CSV rows as shortest round-trip decimal text, formatted and written on a worker thread in
// blocks of kRowsPerBlock rows.
#include "io/csv_writer.h"

#include <charconv>
#include <stdexcept>
#include <system_error>
#include <utility>

namespace ahcsim {
namespace {

// Longest shortest-form double, e.g. "-2.2250738585072014e-308", is 24 characters.
constexpr std::size_t kMaxDoubleChars = 32;

void AppendDouble(std::string* out, double v) {
  char buffer[kMaxDoubleChars];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof(buffer), v);
  if (ec != std::errc()) throw std::runtime_error("CsvWriter: cannot format a double");
  out->append(buffer, end);
}

}  // namespace

CsvWriter::CsvWriter(std::string final_path, std::vector<std::string> columns)
    : file_(std::move(final_path)), columns_(std::move(columns)) {
  if (columns_.empty() || columns_.front() != "time")
    throw std::runtime_error(file_.final_path() + ": the first CSV column must be \"time\"");
  for (const auto& name : columns_) {
    if (name.empty() || name.find_first_of(",\"\r\n") != std::string::npos)
      throw std::runtime_error(file_.final_path() + ": bad CSV column name \"" + name + "\"");
  }
  std::string header;
  for (std::size_t i = 0; i < columns_.size(); ++i) {
    if (i > 0) header += ',';
    header += columns_[i];
  }
  header += '\n';
  file_.stream().write(header.data(), static_cast<std::streamsize>(header.size()));
  if (!file_.stream()) throw std::runtime_error(file_.final_path() + ": write failed");
  filling_.reserve(kRowsPerBlock * columns_.size());
  in_flight_.reserve(kRowsPerBlock * columns_.size());
  worker_ = std::thread([this] { Work(); });
}

CsvWriter::~CsvWriter() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  changed_.notify_all();
  worker_.join();
}

void CsvWriter::WriteRow(std::span<const double> values) {
  if (committed_) throw std::runtime_error(file_.final_path() + ": row written after Commit");
  if (values.size() != columns_.size())
    throw std::runtime_error(file_.final_path() + ": row has " + std::to_string(values.size()) +
                             " values, the header has " + std::to_string(columns_.size()));
  filling_.insert(filling_.end(), values.begin(), values.end());
  ++rows_written_;
  if (filling_.size() >= kRowsPerBlock * columns_.size()) Submit();
}

void CsvWriter::Commit() {
  if (committed_) throw std::runtime_error(file_.final_path() + ": already committed");
  Submit();
  WaitIdle();
  file_.Commit();
  committed_ = true;
}

void CsvWriter::Submit() {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [this] { return !busy_; });
  if (error_) std::rethrow_exception(error_);
  if (filling_.empty()) return;
  std::swap(filling_, in_flight_);  // both keep their capacity: no allocation per block
  filling_.clear();
  busy_ = true;
  lock.unlock();
  changed_.notify_all();
}

void CsvWriter::WaitIdle() {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [this] { return !busy_; });
  if (error_) std::rethrow_exception(error_);
}

void CsvWriter::Work() {
  std::unique_lock lock(mutex_);
  while (true) {
    changed_.wait(lock, [this] { return busy_ || stopping_; });
    if (!busy_) return;  // stopping with nothing left to write
    lock.unlock();
    std::exception_ptr error;
    try {
      FormatAndWrite(in_flight_);
    } catch (...) {
      error = std::current_exception();
    }
    lock.lock();
    if (error) error_ = error;
    busy_ = false;
    changed_.notify_all();
  }
}

void CsvWriter::FormatAndWrite(const std::vector<double>& block) {
  const std::size_t n = columns_.size();
  text_.clear();
  for (std::size_t i = 0; i < block.size(); ++i) {
    AppendDouble(&text_, block[i]);
    text_ += (i + 1) % n == 0 ? '\n' : ',';
  }
  file_.stream().write(text_.data(), static_cast<std::streamsize>(text_.size()));
  if (!file_.stream()) throw std::runtime_error(file_.final_path() + ": write failed");
}

}  // namespace ahcsim
