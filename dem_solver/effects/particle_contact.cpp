#include "effects/particle_contact.hpp"

#include <algorithm>
#include <cstdio>

#include "contact/law_registry.hpp"
#include "contact/linear_spring.hpp"
#include "model.hpp"
#include "parallel.hpp"

namespace porefrac::dem {

ParticleContactEffect::ParticleContactEffect(const ContactLaw& law, double skin)
    : law_(law.clone()), list_(skin) {}

void ParticleContactEffect::rebuild(const Bodies& b) {
  const auto old_pairs = list_.pairs();
  auto old_springs = std::move(springs_);
  list_.build(b);
  const auto& pairs = list_.pairs();
  springs_.assign(pairs.size(), {});
  // Both lists are sorted: merge.
  std::size_t k = 0;
  for (std::size_t p = 0; p < pairs.size() && k < old_pairs.size(); ++p) {
    while (k < old_pairs.size() && old_pairs[k] < pairs[p]) ++k;
    if (k < old_pairs.size() && old_pairs[k] == pairs[p]) springs_[p] = std::move(old_springs[k]);
  }
}

namespace {

// Margin of the candidate feature lists, as a fraction of the smallest dilation radius of the
// spheropolyhedra (at most the Verlet skin): wider lists are remade less often but hold more
// feature pairs that do not touch. On the benchmark's bonded prisms 0.1 to 0.5 give the same
// lists (about 1.5 candidates per contact point: the tiling leaves many feature pairs at exactly
// 2 R), 1.0 lists 17 % more and 2.0 80 % more.
constexpr double kMarginFraction = 0.5;

// Per-thread buffers of the pair loop, kept between pairs and substeps (no allocation once warm).
struct PairScratch {
  std::vector<ContactPoint> points;
  std::vector<Spring> next;
};

// Force, torques and springs of pair (i, j) from its contact points; force(c, v_rel, xi) is the
// law at one point (inlined for the linear spring).
template <class Force>
void pair_loads(const Bodies& b, int i, int j, const std::vector<ContactPoint>& points,
                const std::vector<Spring>& old, std::vector<Spring>& next, const Force& force,
                Vec3& force_i, Vec3& torque_i, Vec3& torque_j) {
  // Local copies: the stores below could alias the body arrays for the compiler.
  const Vec3 x_i = b.x[i], x_j = b.x[j], v_i = b.v[i], v_j = b.v[j];
  const Vec3 w_i = b.omega[i], w_j = b.omega[j];
  SpringMatcher springs(old);
  next.resize(points.size());
  Vec3 f_sum = Vec3::Zero(), t_i = Vec3::Zero(), t_j = Vec3::Zero();
  for (std::size_t k = 0; k < points.size(); ++k) {
    const ContactPoint& c = points[k];
    Vec3 xi = springs.next(c.key);
    // point_velocity of i minus that of j
    const Vec3 v_rel = (v_i + w_i.cross(c.point - x_i)) - (v_j + w_j.cross(c.point - x_j));
    const Vec3 f = force(c, v_rel, xi);
    f_sum += f;
    t_i += (c.point - x_i).cross(f);
    t_j -= (c.point - x_j).cross(f);
    next[k] = {c.key, xi};
  }
  force_i = f_sum;
  torque_i = t_i;
  torque_j = t_j;
}

}  // namespace

bool ParticleContactEffect::candidates_stale(const Bodies& b) const {
  if (x_ref_.size() != b.size()) return true;
  const double limit = 0.5 * margin_;
  for (std::size_t i = 0; i < b.size(); ++i)
    if (!b.is_sphere(i) &&
        displacement_bound(b, i, x_ref_[i], q_ref_[i], b.bound[i] + reach_) > limit)
      return true;
  return false;
}

void ParticleContactEffect::find_candidates(const Bodies& b) {
  if (margin_ < 0.0) {
    double rmin = kNoLimit, rmax = 0.0;
    for (std::size_t i = 0; i < b.size(); ++i) {
      rmax = std::max(rmax, b.radius[i]);
      if (!b.is_sphere(i)) rmin = std::min(rmin, b.radius[i]);
    }
    const bool cores = rmin < kNoLimit && rmin > 0.0;
    margin_ = std::min(list_.skin(), kMarginFraction * (cores ? rmin : list_.skin()));
    reach_ = rmax + margin_;
  }
  ++candidate_builds_;
  world_.update(b, true);
  x_ref_ = b.x;
  q_ref_ = b.q;
  const auto& pairs = list_.pairs();
  const long np = static_cast<long>(pairs.size());
  candidates_.resize(pairs.size());
#pragma omp parallel for schedule(dynamic, 256) if (worth_parallel(np, kCandidateSearchNs))
  for (long p = 0; p < np; ++p) {
    const auto [i, j] = pairs[p];
    if (b.is_sphere(i) || b.is_sphere(j))
      candidates_[p].clear();
    else
      poly_candidates(b, world_, i, j, margin_, candidates_[p]);
  }
  active_.clear();
  // Only the feature pairs of spheropolyhedra make the loop worth threads. Pairs with a sphere
  // do less arithmetic than moving their bodies' and springs' cache lines between the cores
  // costs: on 2 threads a bed of 10^4-3*10^4 spheres ran 15-30 % slower than on one.
  double work = 0.0;
  for (long p = 0; p < np; ++p) {
    const auto [i, j] = pairs[p];
    if (!b.is_sphere(i) && !b.is_sphere(j)) {
      if (candidates_[p].empty()) {
        springs_[p].clear();  // out of reach until the next search
        continue;
      }
      work += kCandidateNs * static_cast<double>(candidates_[p].size());
    }
    active_.push_back(static_cast<int>(p));
  }
  parallel_ = worth_parallel(work);
}

void ParticleContactEffect::add(const Bodies& b, Loads& loads, const Substep& step) {
  world_.update(b, false);
  if (list_.stale(b)) {
    rebuild(b);
    find_candidates(b);
  } else if (candidates_stale(b)) {
    find_candidates(b);
  }
  const auto& pairs = list_.pairs();
  const long na = static_cast<long>(active_.size());
  force_.resize(active_.size());
  torque_i_.resize(active_.size());
  torque_j_.resize(active_.size());
  touching_.resize(active_.size());
  depth_.resize(active_.size());
  // The linear spring without a virtual call per point.
  const auto* linear = dynamic_cast<const LinearSpring*>(law_.get());
  // Static: each thread keeps the same pairs, and their springs stay in its cache.
#pragma omp parallel for schedule(static, 64) if (parallel_)
  for (long a = 0; a < na; ++a) {
    const int p = active_[a];
    const auto [i, j] = pairs[p];
    thread_local PairScratch s;
    s.points.clear();
    if (b.is_sphere(i) || b.is_sphere(j))
      pair_contacts(b, world_, i, j, s.points);
    else
      poly_contacts(b, world_, i, j, candidates_[p].data(), candidates_[p].size(), s.points);
    const std::size_t n = s.points.size();
    touching_[a] = n > 0;
    if (n == 0) {
      springs_[p].clear();
      continue;
    }
    double deepest = 0.0;
    for (const auto& c : s.points) deepest = std::max(deepest, c.overlap);
    depth_[a] = deepest;
    const double inv = b.inverse_mass(i) + b.inverse_mass(j);
    const double m = inv > 0.0 ? 1.0 / inv : 0.0;
    if (linear) {
      const double dashpot = linear->dashpot(m), dt = step.dt;
      pair_loads(
          b, i, j, s.points, springs_[p], s.next,
          [law = *linear, dashpot, dt](const ContactPoint& c, const Vec3& v_rel, Vec3& xi) {
            return law.point_force(c, v_rel, dashpot, dt, xi);
          },
          force_[a], torque_i_[a], torque_j_[a]);
    } else {
      pair_loads(
          b, i, j, s.points, springs_[p], s.next,
          [&](const ContactPoint& c, const Vec3& v_rel, Vec3& xi) {
            return law_->force(c, v_rel, m, step.dt, xi);
          },
          force_[a], torque_i_[a], torque_j_[a]);
    }
    springs_[p].swap(s.next);  // in emission order; the old storage serves the next pair
  }
  for (long a = 0; a < na; ++a) {
    if (!touching_[a]) continue;  // adds nothing
    const auto [i, j] = pairs[active_[a]];
    // Past the thinner shell: into a core (whose rounded shell models the contact), or a
    // sphere's centre inside the other sphere. Contact laws and their stability hold well
    // inside it; the bonded bar at 0.97 x its stability estimate passes it (3.35 R) on its way
    // to speeds of 120 m/s, which no other check sees.
    const double limit = std::min(b.radius[i], b.radius[j]);
    if (depth_[a] > limit && depth_[a] > deepest_.depth * limit)
      deepest_ = {i, j, depth_[a] / limit};
    loads.force[i] += force_[a];
    loads.force[j] -= force_[a];
    loads.torque[i] += torque_i_[a];
    loads.torque[j] += torque_j_[a];
  }
}

std::string ParticleContactEffect::deep_overlap(const Bodies& b) {
  const Deepest d = deepest_;
  deepest_ = {};
  if (d.i < 0) return "";
  char what[400];
  std::snprintf(what, sizeof what,
                "particles %d and %d overlapped by %.3g times the thinner shell radius (past "
                "a rounded shell into a core, or a centre inside the other sphere): the "
                "contact is too soft for the impact, or the substep too long; raise "
                "solid.contact.normal_stiffness or solid.substeps",
                b.id[d.i], b.id[d.j], d.depth);
  return what;
}

void ParticleContactEffect::add_stiffness(const Bodies& b, std::vector<double>& k) const {
  const Bodies touch = widened(b);
  WorldShapes w;
  w.update(touch);
  NeighborList list(0.0);
  list.build(touch);
  const double spring = law_->stiffness();
  std::vector<double> touching(b.size(), 0.0);
  std::vector<ContactPoint> points;
  for (const auto& [i, j] : list.pairs()) {
    points.clear();
    pair_contacts(touch, w, i, j, points);
    touching[i] += spring * static_cast<double>(points.size());
    touching[j] += spring * static_cast<double>(points.size());
  }
  for (std::size_t i = 0; i < b.size(); ++i) k[i] += std::max(spring, touching[i]);
}

std::size_t ParticleContactEffect::active_points() const {
  std::size_t n = 0;
  for (const auto& s : springs_) n += s.size();
  return n;
}

EffectBuilder read_particle_contact(const scene::TableReader& solid, const scene::RunScene&) {
  // A tenth of the smallest bounding radius: rebuilds stay rare, lists stay short.
  constexpr double kDefaultSkinFraction = 0.1;
  const scene::TableReader c = solid.table("contact");
  std::shared_ptr<const ContactLaw> law = read_contact_law(c, kParticleLawKeys);
  const double skin = c.has("skin") ? c.positive("skin") : -1.0;
  c.reject_unknown();
  return [law, skin](Model& m) {
    double bmin = 1e300;
    for (double r : m.bodies.bound) bmin = std::min(bmin, r);
    return std::make_unique<ParticleContactEffect>(*law,
                                                   skin > 0.0 ? skin : kDefaultSkinFraction * bmin);
  };
}

template <class Archive, class Self>
void ParticleContactEffect::members(Archive& a, Self& s) {
  a.all(s.candidates_, s.active_, s.x_ref_, s.q_ref_, s.margin_, s.reach_, s.candidate_builds_,
        s.parallel_, s.force_, s.torque_i_, s.torque_j_, s.touching_, s.depth_, s.deepest_);
}

void ParticleContactEffect::save(io::StateWriter& out) const {
  out.tag("particle_contact");
  list_.save(out);
  world_.save(out);
  save_springs(out, springs_);
  members(out, *this);
}

void ParticleContactEffect::load(io::StateReader& in, const Bodies& b) {
  in.tag("particle_contact");
  list_.load(in);
  world_.load(in);
  load_springs(in, springs_);
  members(in, *this);
  const auto& pairs = list_.pairs();
  const std::size_t na = active_.size();
  bool fits = springs_.size() == pairs.size() && candidates_.size() == pairs.size() &&
              force_.size() == na && torque_i_.size() == na && torque_j_.size() == na &&
              touching_.size() == na && depth_.size() == na && world_.box.size() == b.size();
  for (const auto& [i, j] : pairs) fits = fits && i >= 0 && j > i && j < static_cast<int>(b.size());
  for (int p : active_) fits = fits && p >= 0 && p < static_cast<int>(pairs.size());
  if (!fits) in.corrupt("its particle contacts do not fit the scene's particles");
}

}  // namespace porefrac::dem
