#include "effects/cohesion.hpp"
#include "parallel.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "bonds/weibull.hpp"
#include "model.hpp"

namespace porefrac::dem {
namespace {

struct BondSpec {
  BondMaterial material;
  double threshold = 0.0;         // eps_th^0
  bool threshold_is_mean = true;  // else the Weibull scale
  double shape = 0.0;             // Weibull m; 0: every bond gets eps_th^0
  double max_gap = -1.0;          // m; < 0: R_a + R_b
};

BondSpec read_bonds(const scene::TableReader& b) {
  BondSpec s;
  s.material = {b.positive("normal_modulus"), b.positive("tangential_modulus")};
  s.threshold = b.positive("threshold");
  const std::string meaning = b.string("threshold_is");
  if (meaning != "mean" && meaning != "scale")
    b.fail("threshold_is", "must be \"mean\" or \"scale\"");
  s.threshold_is_mean = meaning == "mean";
  if (b.has("weibull_shape") && b.has("heterogeneity"))
    b.fail("heterogeneity", "give weibull_shape or heterogeneity, not both");
  if (b.has("weibull_shape")) s.shape = b.positive("weibull_shape");
  if (b.has("heterogeneity")) {
    try {
      s.shape = weibull_shape_for_cv(b.positive("heterogeneity"));
    } catch (const std::invalid_argument&) {
      b.fail("heterogeneity", "no Weibull shape in [0.05, 1e4] has this h_s");
    }
  }
  s.max_gap = b.has("max_gap") ? b.positive("max_gap") : -1.0;
  b.reject_unknown();
  return s;
}

// Draws every bond's threshold (seed eq. 18) and logs the realized mean and spread.
void assign_thresholds(const BondSpec& spec, std::uint64_t seed, Model& m) {
  Bonds& bonds = m.bonds;
  const double shape = spec.shape;
  std::ostringstream os;
  if (shape > 0.0) {
    const double scale =
        spec.threshold_is_mean ? spec.threshold / std::tgamma(1.0 + 1.0 / shape) : spec.threshold;
    bonds.threshold = weibull_samples(bonds.size(), scale, shape, seed);
    os << "solid: bond thresholds Weibull m = " << shape << " (h_s = " << weibull_cv(shape)
       << "), scale " << scale << ", expected mean " << weibull_mean(scale, shape);
  } else {
    bonds.threshold.assign(bonds.size(), spec.threshold);
    os << "solid: bond thresholds uniform " << spec.threshold;
  }
  double mean = 0.0, var = 0.0;
  for (double t : bonds.threshold) mean += t;
  mean /= std::max<std::size_t>(1, bonds.size());
  for (double t : bonds.threshold) var += (t - mean) * (t - mean);
  var /= std::max<std::size_t>(1, bonds.size() > 1 ? bonds.size() - 1 : 1);
  os << "; realized mean " << mean << ", coefficient of variation "
     << (mean > 0.0 ? std::sqrt(var) / mean : 0.0) << " over " << bonds.size() << " bonds";
  m.log.push_back(os.str());
}

}  // namespace

EffectBuilder read_cohesion(const scene::TableReader& solid, const scene::RunScene& run) {
  const BondSpec spec = read_bonds(solid.table("bonds"));
  const std::uint64_t seed = run.run.seed;
  return [spec, seed](Model& m) {
    m.bonds = find_bonds(m.bodies, spec.max_gap);
    assign_thresholds(spec, seed, m);
    return std::make_unique<CohesionEffect>(m.bonds, spec.material);
  };
}

CohesionEffect::CohesionEffect(Bonds& bonds, const BondMaterial& material)
    : bonds_(bonds), mat_(material) {}

void CohesionEffect::add(const Bodies& b, Loads& loads, const Substep& step) {
  const long n = static_cast<long>(bonds_.size());
  force_.assign(n, Vec3::Zero());
  state_.resize(n);
  breaks_.assign(n, 0);
#pragma omp parallel for schedule(static) if (worth_parallel(n, kBondNs))
  for (long k = 0; k < n; ++k) {
    if (!bonds_.intact[k]) continue;
    const BondState s = bond_state(b, bonds_, k);
    state_[k] = s;
    if ((s.eps_n + s.eps_t) / bonds_.threshold[k] > 1.0) {
      breaks_[k] = 1;
      continue;
    }
    const double a = bonds_.area[k];
    force_[k] =
        mat_.normal_modulus * a * s.eps_n * s.n + mat_.tangential_modulus * a * s.eps_t * s.t;
  }
  for (long k = 0; k < n; ++k) {
    if (breaks_[k]) {
      const BondState& s = state_[k];
      bonds_.intact[k] = 0;
      bonds_.events.push_back({bonds_.id[k], b.id[bonds_.a[k]], b.id[bonds_.b[k]], step.time,
                               0.5 * (s.end_a + s.end_b), s.eps_n, s.eps_t, s.eps_t > s.eps_n});
      continue;
    }
    if (!bonds_.intact[k]) continue;
    const int i = bonds_.a[k], j = bonds_.b[k];
    const BondState& s = state_[k];
    if (const double ratio = (s.eps_n + s.eps_t) / bonds_.threshold[k]; ratio > peak_ratio_) {
      peak_ratio_ = ratio;
      peak_bond_ = bonds_.id[k];
      peak_time_ = step.time;
    }
    loads.force[i] += force_[k];
    loads.force[j] -= force_[k];
    loads.torque[i] += (s.end_a - b.x[i]).cross(force_[k]);
    loads.torque[j] -= (s.end_b - b.x[j]).cross(force_[k]);
  }
}

std::string CohesionEffect::report() const {
  if (peak_bond_ < 0) return {};
  std::ostringstream os;
  os << "solid: peak load of an intact bond (|eps_n| + |eps_t|) / eps_th = " << peak_ratio_
     << " (bond " << peak_bond_ << ", t = " << peak_time_ << " s)";
  return os.str();
}

void CohesionEffect::add_stiffness(const Bodies&, std::vector<double>& k) const {
  const double m = std::max(mat_.normal_modulus, mat_.tangential_modulus);
  for (std::size_t q = 0; q < bonds_.size(); ++q) {
    const double kb = m * bonds_.area[q] / bonds_.gap[q];
    k[bonds_.a[q]] += kb;
    k[bonds_.b[q]] += kb;
  }
}

// The bonds themselves (which hold) are the model's, saved with it.
void CohesionEffect::save(io::StateWriter& out) const {
  out.tag("cohesion");
  out.all(force_, state_, breaks_, peak_ratio_, peak_bond_, peak_time_);
}

void CohesionEffect::load(io::StateReader& in, const Bodies&) {
  in.tag("cohesion");
  in.all(force_, state_, breaks_, peak_ratio_, peak_bond_, peak_time_);
  const std::size_t n = bonds_.size();
  for (std::size_t size : {force_.size(), state_.size(), breaks_.size()})
    if (size != 0 && size != n) in.corrupt("its bond forces do not fit the scene's bonds");
}

}  // namespace porefrac::dem
