#include "design/loop_family.hpp"

#include <cmath>
#include <optional>
#include <random>

#include <gtest/gtest.h>

#include "design/pid.hpp"
#include "design/zoh.hpp"
#include "tests/design/dct_like_plant.hpp"

namespace dctsync::design {
namespace {

// |a − b| <= 1e-12·|a| (both missing, or both present).
void ExpectClose(const std::optional<double>& a, const std::optional<double>& b, const char* what) {
  ASSERT_EQ(a.has_value(), b.has_value()) << what;
  if (a) {
    EXPECT_LE(std::abs(*a - *b), 1e-12 * std::abs(*a)) << what << ": " << *a << " vs " << *b;
  }
}

void ExpectSameCrossings(const std::vector<Crossing>& a, const std::vector<Crossing>& b, const char* what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (std::size_t i = 0; i < a.size(); ++i) {
    ExpectClose(a[i].frequency_rad_per_s, b[i].frequency_rad_per_s, what);
    ExpectClose(a[i].value, b[i].value, what);
  }
}

// The family's margins of C·P against ComputeMargins of the series loop built directly.
void ExpectSameMargins(const Margins& direct, const Margins& reused) {
  ExpectClose(direct.gain_margin, reused.gain_margin, "gain margin");
  ExpectClose(direct.gain_margin_dB, reused.gain_margin_dB, "gain margin dB");
  ExpectClose(direct.phase_crossover_rad_per_s, reused.phase_crossover_rad_per_s, "phase crossover");
  ExpectClose(direct.phase_margin_deg, reused.phase_margin_deg, "phase margin");
  ExpectClose(direct.gain_crossover_rad_per_s, reused.gain_crossover_rad_per_s, "gain crossover");
  ExpectClose(direct.delay_margin_s, reused.delay_margin_s, "delay margin");
  ExpectSameCrossings(direct.phase_crossovers, reused.phase_crossovers, "phase crossovers");
  ExpectSameCrossings(direct.gain_crossovers, reused.gain_crossovers, "gain crossovers");
  ExpectClose(direct.ms, reused.ms, "Ms");
  ExpectClose(direct.mt, reused.mt, "Mt");
  ExpectClose(direct.disk.alpha, reused.disk.alpha, "disk margin");
}

// Random PID gains over decades around `nominal`, each member's margins by both routes.
// Returns how many members shared the family's grid.
int CompareDiscretePidMembers(const DiscreteTransferFunction& plant, PidController nominal, const MarginOptions& options,
                              int draws, unsigned seed) {
  const double T = plant.sample_time_s;
  const FrequencyFunction p = ToFrequencyFunction(plant);
  const Polynomial pid_den = DiscretePid(nominal, T).den;
  const LoopFamily family({p.num, pid_den * p.den, p.delay_s, T}, options);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> decades(-1.0, 1.0);
  int shared = 0;
  for (int i = 0; i < draws; ++i) {
    const PidController c{nominal.K * std::pow(10.0, 0.7 * decades(rng)), nominal.Ki_per_s * std::pow(10.0, decades(rng)),
                          nominal.Kd_s * std::pow(10.0, decades(rng))};
    const DiscreteTransferFunction pid = DiscretePid(c, T);
    SCOPED_TRACE(::testing::Message() << "K " << c.K << " Ki " << c.Ki_per_s << " Kd " << c.Kd_s);
    shared += family.SharesGrid(pid.num);
    ExpectSameMargins(ComputeMargins(Series(pid, plant), options), family.ComputeMargins(pid.num));
  }
  return shared;
}

TEST(LoopFamily, DiscretePidOnTheFifthOrderPlantMatchesTheDirectRoute) {
  const DiscreteTransferFunction plant = Discretize(testing::FifthOrderPlant(), 2e-3);
  MarginOptions crossovers;
  crossovers.peaks = false;
  EXPECT_EQ(CompareDiscretePidMembers(plant, {2000.0, 50.0, 5e-3}, crossovers, 150, 1), 150);
  EXPECT_EQ(CompareDiscretePidMembers(plant, {2000.0, 50.0, 5e-3}, MarginOptions{}, 40, 2), 40);  // with Ms, Mt, disk
}

TEST(LoopFamily, DiscretePidOnASecondOrderLagWithDelayMatchesTheDirectRoute) {
  // Not an integrating plant: 2/((s + 1)(0.2 s + 1)) with 30 ms delay, 10 ms samples, 1 sample more.
  DiscreteTransferFunction plant = Discretize({{2.0}, Polynomial{1.0, 1.0} * Polynomial{0.2, 1.0}, 0.03}, 0.01);
  plant.delay_samples += 1;
  // Here the PID's zeros can lie below the plant's dynamics and widen the grid: those members take
  // the direct route; the rest must share the grid and agree.
  const int shared = CompareDiscretePidMembers(plant, {1.5, 1.0, 0.05}, MarginOptions{}, 150, 3);
  EXPECT_GT(shared, 0);
}

TEST(LoopFamily, ContinuousPidWithDelayMatchesTheDirectRoute) {
  const TransferFunction plant = testing::FifthOrderPlant();
  const FrequencyFunction p = ToFrequencyFunction(plant);
  const LoopFamily family({p.num, ContinuousPid({1.0, 1.0, 1.0}).den * p.den, p.delay_s, 0.0}, MarginOptions{});
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> decades(-1.0, 1.0);
  int shared = 0;
  for (int i = 0; i < 60; ++i) {
    const PidController c{500.0 * std::pow(10.0, 0.7 * decades(rng)), 20.0 * std::pow(10.0, decades(rng)),
                          2e-3 * std::pow(10.0, decades(rng))};
    const TransferFunction pid = ContinuousPid(c);
    SCOPED_TRACE(::testing::Message() << "K " << c.K << " Ki " << c.Ki_per_s << " Kd " << c.Kd_s);
    shared += family.SharesGrid(pid.num);
    ExpectSameMargins(ComputeMargins(Series(pid, plant)), family.ComputeMargins(pid.num));
  }
  EXPECT_GT(shared, 0);
}

TEST(LoopFamily, GatedGridTakesTheDirectRoute) {
  const DiscreteTransferFunction plant = Discretize(testing::FifthOrderPlant(), 2e-3);
  const FrequencyFunction p = ToFrequencyFunction(plant);
  MarginOptions gated;
  gated.delay_points_min_gain = 0.5;
  const DiscreteTransferFunction pid = DiscretePid({2000.0, 50.0, 5e-3}, 2e-3);
  const LoopFamily family({p.num, pid.den * p.den, p.delay_s, p.sample_time_s}, gated);
  EXPECT_FALSE(family.SharesGrid(pid.num));
  ExpectSameMargins(ComputeMargins(Series(pid, plant), gated), family.ComputeMargins(pid.num));
}

}  // namespace
}  // namespace dctsync::design
