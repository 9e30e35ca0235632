// The dog-tooth contact law against closed forms: geometry, impact conservation and dissipation,
// mirror symmetry, and one sliding-indexing case worked out by hand.

#include "sim/plant/dog_teeth.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace dctsync::sim::plant {
namespace {

constexpr double kInertia = 0.002;  // J_i, kg m² (the hand-computed case below)

SleeveParams Sleeve(double friction, double restitution) {
  SleeveParams s;
  s.dog_teeth.chamfer_friction = friction;
  s.dog_teeth.restitution = restitution;
  return s;
}

// t·M·v for flank d: along the flank tangent the contact gives no impulse.
double TangentialMomentum(const SleeveParams& s, int flank, const ToothVelocity& v) {
  const double a = s.dog_teeth.chamfer_angle_from_axial_deg * M_PI / 180.0;
  const double r = s.dog_teeth.pitch_radius_m;
  return std::cos(a) * s.mass_kg * v.q_m_per_s - flank * std::sin(a) * (kInertia / (r * r)) * v.y_m_per_s;
}

TEST(DogTeeth, GeometrySpansTheThesisZone) {
  const SleeveParams s;
  const DogTeeth teeth(s, kInertia);
  const double p = 2.0 * M_PI * 0.04 / 36.0;
  EXPECT_NEAR(teeth.pitch_m(), p, 1e-15);
  const double h = (p - 0.2e-3 - 0.3e-3) / (2.0 * std::tan(65.0 * M_PI / 180.0));
  EXPECT_NEAR(teeth.mesh_m() - teeth.tip_m(), h, 1e-15);
  EXPECT_NEAR(teeth.tip_m(), 3.49e-3, 0.01e-3);  // the thesis' l_dogg,start = 3.5 mm
  // The flank plane passes through the land's edge at the tips and the backlash edge at full depth.
  EXPECT_NEAR(teeth.FlankGap(1, teeth.tip_m(), teeth.land_edge_m()), 0.0, 1e-15);
  EXPECT_NEAR(teeth.FlankGap(-1, teeth.mesh_m(), -0.5 * teeth.backlash_m()), 0.0, 1e-15);
  EXPECT_GT(teeth.FlankGap(1, 0.5 * (teeth.tip_m() + teeth.mesh_m()), 0.0), 0.0);
  EXPECT_NEAR(teeth.Wrap(0.6 * p), -0.4 * p, 1e-15);
  EXPECT_NEAR(teeth.Wrap(-0.5 * p), -0.5 * p, 1e-15);
}

TEST(DogTeeth, FrictionlessPlasticTouchConservesTangentialMomentumAndLosesTheReducedMassEnergy) {
  const SleeveParams s = Sleeve(0.0, 0.0);
  const DogTeeth teeth(s, kInertia);
  const double a = 65.0 * M_PI / 180.0, r = 0.04;
  // m* = 1/W_nn, W_nn = sin²α/m_s + cos²α·r²/J_i.
  const double reduced = 1.0 / (std::sin(a) * std::sin(a) / s.mass_kg + std::cos(a) * std::cos(a) * r * r / kInertia);
  for (const int flank : {1, -1})
    for (const ToothVelocity v : {ToothVelocity{0.1, 0.0}, ToothVelocity{0.05, flank * 0.02}, ToothVelocity{0.2, -flank * 0.1}}) {
      const double v_n = teeth.FlankGapRate(flank, v);
      ASSERT_LT(v_n, 0.0);
      const ToothImpact hit = teeth.FlankImpact(flank, v);
      EXPECT_NEAR(TangentialMomentum(s, flank, hit.after), TangentialMomentum(s, flank, v), 1e-15);
      EXPECT_NEAR(teeth.FlankGapRate(flank, hit.after), 0.0, 1e-15);
      EXPECT_NEAR(teeth.Energy(v) - teeth.Energy(hit.after), 0.5 * reduced * v_n * v_n, 1e-15);
    }
}

TEST(DogTeeth, ElasticFrictionlessTouchDissipatesNothing) {
  const SleeveParams s = Sleeve(0.0, 1.0);
  const DogTeeth teeth(s, kInertia);
  const ToothVelocity v{0.15, 0.03};
  const ToothImpact hit = teeth.FlankImpact(1, v);
  EXPECT_NEAR(teeth.Energy(hit.after), teeth.Energy(v), 1e-15);
  EXPECT_NEAR(teeth.FlankGapRate(1, hit.after), -teeth.FlankGapRate(1, v), 1e-15);
  const ToothImpact tip = teeth.TipImpact(v);
  EXPECT_NEAR(teeth.Energy(tip.after), teeth.Energy(v), 1e-15);
}

TEST(DogTeeth, FrictionDissipatesAtLeastAsMuchAsNoFriction) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> q(0.01, 0.3), y(-0.2, 0.2), e(0.0, 1.0), mu(0.01, 0.15);
  for (int i = 0; i < 2000; ++i) {
    const double restitution = e(rng);
    const DogTeeth smooth(Sleeve(0.0, restitution), kInertia);
    const DogTeeth rough(Sleeve(mu(rng), restitution), kInertia);
    const ToothVelocity v{q(rng), y(rng)};
    for (const int flank : {1, -1}) {
      if (smooth.FlankGapRate(flank, v) >= 0.0) continue;  // not closing
      const double lost_smooth = smooth.Energy(v) - smooth.Energy(smooth.FlankImpact(flank, v).after);
      const double lost_rough = rough.Energy(v) - rough.Energy(rough.FlankImpact(flank, v).after);
      EXPECT_GE(lost_rough, lost_smooth - 1e-15) << "q̇ " << v.q_m_per_s << " ẏ " << v.y_m_per_s << " flank " << flank;
      EXPECT_GE(lost_rough, -1e-15);
    }
    const double tip_smooth = smooth.Energy(v) - smooth.Energy(smooth.TipImpact(v).after);
    const double tip_rough = rough.Energy(v) - rough.Energy(rough.TipImpact(v).after);
    EXPECT_GE(tip_rough, tip_smooth - 1e-15);
  }
}

TEST(DogTeeth, MirroredTouchGivesTheMirroredVelocities) {
  const DogTeeth teeth(Sleeve(0.08, 0.3), kInertia);
  for (const ToothVelocity v : {ToothVelocity{0.1, 0.05}, ToothVelocity{0.1, -0.05}, ToothVelocity{0.02, 0.3}}) {
    const ToothImpact a = teeth.FlankImpact(1, v);
    const ToothImpact b = teeth.FlankImpact(-1, {v.q_m_per_s, -v.y_m_per_s});
    EXPECT_DOUBLE_EQ(a.after.q_m_per_s, b.after.q_m_per_s);
    EXPECT_DOUBLE_EQ(a.after.y_m_per_s, -b.after.y_m_per_s);
    EXPECT_EQ(a.stuck, b.stuck);
  }
}

// Worked by hand: α = 65° (sin 0.906308, cos 0.422618), m_s = 0.25 kg (1/m_s = 4), r = 0.04 m,
// J_i = 0.002 kg m² (r²/J_i = 0.8), μ_c = 0.08; the + flank, sliding inward (s = +1) under 100 N
// inward and no circumferential force. n = (−0.906308, −0.422618), t = (0.422618, −0.906308),
// f = n − μ·t = (−0.940117, −0.350113); λ = 0.906308·4·100 / (0.906308·4·0.940117 + 0.422618·0.8·0.350113)
// = 362.523 / 3.526505 = 102.800 N; axial force λ(sin α + μ cos α) = 96.645 N; q̈ = 4·(100 − 96.645)
// = 13.42 m/s²; ÿ = 0.8·102.800·(−0.350113) = −28.79 m/s², so n·a = −12.16 + 12.17 ≈ 0.
TEST(DogTeeth, SlidingIndexingMatchesTheHandComputation) {
  SleeveParams s = Sleeve(0.08, 0.3);
  s.mass_kg = 0.25;
  const DogTeeth teeth(s, kInertia);
  double normal = 0.0;
  const ToothForce f = teeth.FlankSliding(1, 1, 100.0, 0.0, &normal);
  EXPECT_NEAR(normal, 102.800, 0.005);
  EXPECT_NEAR(-f.q_N, 96.645, 0.005);
  const double a = 65.0 * M_PI / 180.0;
  EXPECT_NEAR(-f.q_N, normal * (std::sin(a) + 0.08 * std::cos(a)), 1e-12);
  const double q_dd = (100.0 + f.q_N) / 0.25, y_dd = f.y_N * 0.04 * 0.04 / kInertia;
  EXPECT_NEAR(q_dd, 13.42, 0.01);
  EXPECT_NEAR(-std::sin(a) * q_dd - std::cos(a) * y_dd, 0.0, 1e-12);
}

TEST(DogTeeth, HoldingBalancesTheAppliedForces) {
  const DogTeeth teeth(Sleeve(0.1, 0.3), kInertia);
  double normal = 0.0, tangential = 0.0;
  const ToothForce f = teeth.FlankHolding(-1, 50.0, 10.0, &normal, &tangential);
  EXPECT_DOUBLE_EQ(f.q_N, -50.0);
  EXPECT_DOUBLE_EQ(f.y_N, -10.0);
  const double a = 65.0 * M_PI / 180.0;
  EXPECT_NEAR(normal, 50.0 * std::sin(a) - 10.0 * std::cos(a), 1e-12);
  EXPECT_NEAR(normal * normal + tangential * tangential, 50.0 * 50.0 + 10.0 * 10.0, 1e-9);
}

}  // namespace
}  // namespace dctsync::sim::plant
