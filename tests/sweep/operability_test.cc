// Operability: criteria, the Hs x period table per group, and the scatter weighting, against
// hand-counted cases.
#include "sweep/operability.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace ahcsim {
namespace {

const std::vector<std::string> kColumns = {"payload_heave_p2p_m", "peak_pressure_Pa",
                                           "relief_pressure_Pa", "end_stop_events"};

TEST(Criterion, ParsesNumbersColumnsAndEveryOperator) {
  const Criterion a = ParseCriterion(" payload_heave_p2p_m<=0.2 ", kColumns);
  EXPECT_EQ(a.lhs, "payload_heave_p2p_m");
  EXPECT_EQ(a.op, CompareOp::kLessEqual);
  ASSERT_TRUE(a.rhs_value);
  EXPECT_EQ(*a.rhs_value, 0.2);
  const Criterion b = ParseCriterion("peak_pressure_Pa < relief_pressure_Pa", kColumns);
  EXPECT_EQ(b.op, CompareOp::kLess);
  EXPECT_EQ(b.rhs_column, "relief_pressure_Pa");
  EXPECT_EQ(ParseCriterion("end_stop_events == 0", kColumns).op, CompareOp::kEqual);
  EXPECT_EQ(ParseCriterion("end_stop_events != 0", kColumns).op, CompareOp::kNotEqual);
  EXPECT_EQ(ParseCriterion("end_stop_events >= 1", kColumns).op, CompareOp::kGreaterEqual);
  EXPECT_EQ(ParseCriterion("end_stop_events > 1e-3", kColumns).op, CompareOp::kGreater);
}

TEST(Criterion, RefusesMalformedAndUnknownColumns) {
  for (const char* bad :
       {"payload_heave_p2p_m", "<= 0.2", "payload_heave_p2p_m <=", "a <= b <= c",
        "payload_heave_p2p_m <= nan", "payload_heave <= 0.2", "payload_heave_p2p_m <= relief"})
    EXPECT_THROW(ParseCriterion(bad, kColumns), std::invalid_argument) << bad;
}

TEST(Criterion, HoldsOnlyWhenEveryNamedColumnIsPresent) {
  const Criterion c = ParseCriterion("peak_pressure_Pa < relief_pressure_Pa", kColumns);
  EXPECT_TRUE(CriterionHolds(c, {{"peak_pressure_Pa", 2e7}, {"relief_pressure_Pa", 2.5e7}}));
  EXPECT_FALSE(CriterionHolds(c, {{"peak_pressure_Pa", 2.5e7}, {"relief_pressure_Pa", 2.5e7}}));
  EXPECT_FALSE(CriterionHolds(c, {{"peak_pressure_Pa", 2e7}}));
  EXPECT_FALSE(CriterionHolds(ParseCriterion("end_stop_events == 0", kColumns), {}));
}

OperabilityCase Case(double Hs, double Tz, bool operable, const std::string& group = "pid",
                     double shown = 0.1) {
  OperabilityCase c;
  c.group = {{"controller.type", group}};
  c.Hs_m = Hs;
  c.period_s = Tz;  // period given as Tz itself here
  c.Tz_s = Tz;
  c.has_result = c.ran = true;
  c.operable = operable;
  c.shown_value = shown;
  return c;
}

// Scatter classes of 1 m x 1 s, every count 1: Hs centres 0.5, 1.5, 2.5; Tz 5, 6, 7, 8.
ScatterTable UnitScatter() {
  ScatterTable s;
  s.name = "unit";
  s.Hs_m = {0.5, 1.5, 2.5};
  s.Tz_s = {5, 6, 7, 8};
  s.counts.assign(12, 1.0);
  return s;
}

TEST(OperabilityTables, GridCellsAndScatterWeightingByHand) {
  // Column Tz 5 s: operable at Hs 1 and 2, not 3 (limit 2 m). Column Tz 7 s: only Hs 1 (limit 1).
  const std::vector<OperabilityCase> cases = {Case(1, 5, true),  Case(2, 5, true),
                                              Case(3, 5, false), Case(1, 7, true),
                                              Case(2, 7, false), Case(3, 7, false)};
  const ScatterTable scatter = UnitScatter();
  const auto tables = BuildOperabilityTables(cases, true, &scatter);
  ASSERT_EQ(tables.size(), 1u);
  const OperabilityTable& t = tables[0];
  EXPECT_EQ(t.label, "controller.type=pid");
  ASSERT_EQ(t.Hs_m, (std::vector<double>{1, 2, 3}));
  ASSERT_EQ(t.period_s, (std::vector<double>{5, 7}));
  EXPECT_TRUE(t.At(1, 0).Operable());
  EXPECT_FALSE(t.At(1, 1).Operable());
  // Operable classes (upper Hs edge <= limit): Tz 5: 0-1, 1-2 m; Tz 6 (between the columns,
  // the lower limit, 1 m): 0-1 m; Tz 7: 0-1 m. Tz 8 is outside the grid: not assessed.
  ASSERT_TRUE(t.scatter_operable);
  EXPECT_DOUBLE_EQ(*t.scatter_operable, 4.0 / 12.0);
  EXPECT_DOUBLE_EQ(*t.scatter_assessed, 9.0 / 12.0);
}

TEST(OperabilityTables, ClassesAboveAFullyOperableColumnAreNotAssessed) {
  const ScatterTable scatter = UnitScatter();
  const auto tables = BuildOperabilityTables({Case(1, 5, true), Case(1, 8, true)}, true, &scatter);
  ASSERT_EQ(tables.size(), 1u);
  // Hs 0-1 m at Tz 5..8 is operable (4 classes); above 1 m nothing was simulated.
  EXPECT_DOUBLE_EQ(*tables[0].scatter_operable, 4.0 / 12.0);
  EXPECT_DOUBLE_EQ(*tables[0].scatter_assessed, 4.0 / 12.0);
}

TEST(OperabilityTables, CombinedCasesMustAllPassAndShowTheWorstValue) {
  std::vector<OperabilityCase> cases = {Case(1, 5, true, "pid", 0.1), Case(1, 5, false, "pid", 0.3),
                                        Case(1, 5, true, "dob_ancc", 0.02),
                                        Case(1, 5, true, "dob_ancc", 0.05)};
  cases[1].ran = false;  // e.g. a diverged seed
  const auto tables = BuildOperabilityTables(cases, true, nullptr);
  ASSERT_EQ(tables.size(), 2u);
  EXPECT_EQ(tables[0].At(0, 0).cases, 2);
  EXPECT_EQ(tables[0].At(0, 0).failed, 1);
  EXPECT_FALSE(tables[0].At(0, 0).Operable());
  EXPECT_DOUBLE_EQ(*tables[0].At(0, 0).shown_value, 0.3);
  EXPECT_TRUE(tables[1].At(0, 0).Operable());
  EXPECT_DOUBLE_EQ(*tables[1].At(0, 0).shown_value, 0.05);
  EXPECT_FALSE(tables[1].scatter_operable);
}

}  // namespace
}  // namespace ahcsim
