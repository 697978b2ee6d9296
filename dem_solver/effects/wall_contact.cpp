#include "effects/wall_contact.hpp"

#include <algorithm>
#include <cstdio>

#include "contact/law_registry.hpp"
#include "parallel.hpp"
#include "run/faces.hpp"

namespace porefrac::dem {

std::vector<Wall> box_walls(const Vec3& size) {
  std::vector<Wall> w;
  for (int a = 0; a < 3; ++a) {
    const Vec3 e = Vec3::Unit(a);
    w.push_back({Vec3::Zero(), e});
    w.push_back({size[a] * e, -e});
  }
  return w;
}

WallContactEffect::WallContactEffect(std::vector<Wall> walls, const ContactLaw& law)
    : walls_(std::move(walls)), law_(law.clone()) {}

void WallContactEffect::add(const Bodies& b, Loads& loads, const Substep& step) {
  world_.update(b, false);  // vertices only
  springs_.resize(b.size());
  depth_.resize(b.size(), 0.0);
  const long n = static_cast<long>(b.size());
  // Static: each thread keeps the same bodies, and their springs stay in its cache.
#pragma omp parallel for schedule(static, 64) if (worth_parallel(n, kWallBodyNs))
  for (long i = 0; i < n; ++i) {
    if (b.fixed[i] == kFixAll) continue;
    thread_local std::vector<ContactPoint> points;
    thread_local std::vector<Spring> next;
    points.clear();
    for (std::size_t k = 0; k < walls_.size(); ++k)
      wall_contacts(b, world_, i, walls_[k], static_cast<int>(k), points);
    if (points.empty() && springs_[i].empty()) continue;
    next.clear();
    Vec3 f = Vec3::Zero(), t = Vec3::Zero();
    const double m = b.mass[i];
    for (const auto& c : points) {
      depth_[i] = std::max(depth_[i], c.overlap);
      Vec3 xi = find_spring(springs_[i], c.key);
      const Vec3 fc = law_->force(c, point_velocity(b, i, c.point), m, step.dt, xi);
      f += fc;
      t += (c.point - b.x[i]).cross(fc);
      next.push_back({c.key, xi});
    }
    std::sort(next.begin(), next.end(),
              [](const Spring& a, const Spring& c) { return a.key < c.key; });
    springs_[i].swap(next);  // the old storage serves the next body
    loads.force[i] += f;
    loads.torque[i] += t;
  }
}

void WallContactEffect::add_stiffness(const Bodies& b, std::vector<double>& k) const {
  const Bodies touch = widened(b);
  WorldShapes w;
  w.update(touch);
  const double spring = law_->stiffness();
  std::vector<ContactPoint> points;
  for (std::size_t i = 0; i < b.size(); ++i) {
    points.clear();
    for (std::size_t n = 0; n < walls_.size(); ++n)
      wall_contacts(touch, w, i, walls_[n], static_cast<int>(n), points);
    k[i] += spring * static_cast<double>(std::max<std::size_t>(1, points.size()));
  }
}

std::string WallContactEffect::deep_overlap(const Bodies& b) {
  std::size_t worst = 0;
  double d = 0.0;  // the deepest overlap in shell radii
  for (std::size_t i = 0; i < depth_.size(); ++i)
    if (b.radius[i] > 0.0 && depth_[i] > d * b.radius[i]) {
      d = depth_[i] / b.radius[i];
      worst = i;
    }
  std::fill(depth_.begin(), depth_.end(), 0.0);
  if (d <= 1.0) return "";
  char what[320];
  std::snprintf(what, sizeof what,
                "particle %d overlapped a wall by %.3g times its shell radius (its core "
                "or centre beyond the wall): the wall is too soft for the impact; raise "
                "solid.wall_stiffness",
                b.id[worst], d);
  return what;
}

std::size_t WallContactEffect::active_points() const {
  std::size_t n = 0;
  for (const auto& s : springs_) n += s.size();
  return n;
}

EffectBuilder read_wall_contact(const scene::TableReader& t, const scene::RunScene& run) {
  std::shared_ptr<const ContactLaw> law = read_contact_law(t, kWallLawKeys);
  const std::vector<Wall> all = box_walls(Vec3(run.domain.size.data()));
  std::vector<Wall> walls;
  if (!t.has("walls")) {
    walls = all;
  } else {
    const std::set<std::string> names = t.string_set("walls");
    for (const auto& n : names)
      if (!scene::face_index(n))
        t.fail("walls", "unknown entry '" + n + "' (faces: " + scene::kFaceList + ")");
    for (int k = 0; k < scene::kFaces; ++k)
      if (names.count(scene::kFaceNames[k])) walls.push_back(all[k]);
  }
  return [law, walls](Model&) { return std::make_unique<WallContactEffect>(walls, *law); };
}

void WallContactEffect::save(io::StateWriter& out) const {
  out.tag("wall_contact");
  world_.save(out);
  save_springs(out, springs_);
  out.put(depth_);
}

void WallContactEffect::load(io::StateReader& in, const Bodies& b) {
  in.tag("wall_contact");
  world_.load(in);
  load_springs(in, springs_);
  in.get(depth_);
  if ((!springs_.empty() && springs_.size() != b.size()) ||
      (!depth_.empty() && depth_.size() != b.size()))
    in.corrupt("its wall contacts do not fit the scene's particles");
}

}  // namespace porefrac::dem
