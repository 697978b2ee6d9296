#include "lbm_model.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

#include "dormant.hpp"
#include "psm_cell.hpp"

namespace porefrac::lbm {
namespace {

template <class T>
class Model final : public FluidModel {
 public:
  explicit Model(const ModelSetup& s)
      : s_(s), grid_(s.cells[0], s.cells[1], s.cells[2]), boundaries_(grid_, s.boundaries) {
    for (const auto& [distance, gamma] : s.static_solids)
      add_static_solid(grid_, distance, gamma, s.sampling_depth, static_links_);
    merge_static();
    group_wall_links();
  }

  void set_particles(const std::vector<ParticleMotion>& p) override {
    particles_ = p;
    cover(grid_, fixed_links_, particles_, s_.sampling_depth, cov_);
    update_asleep(grid_, s_.dormancy, cov_, link_loads_, false);
  }
  void set_channels(const porefrac::bonds_t& bonds, double gamma) override {
    channels_ = flow_channels(grid_, bonds, s_.units, gamma);
    merge_static();
  }
  void set_channel_drag(const std::vector<int>& ids) override {
    particle_ids_ = ids;
    channel_drag_ = true;
    index_grains();
  }
  double channel_solid() const override {
    double sum = 0.0;
    for (const Channel& c : channels_)
      for (const Link& l : c.links) sum += l.gamma;
    return sum;
  }
  std::size_t open_channels(const std::vector<std::int32_t>& bonds) override {
    const std::size_t before = channels_.size();
    std::erase_if(channels_, [&](const Channel& c) {
      return std::find(bonds.begin(), bonds.end(), c.bond) != bonds.end();
    });
    if (channels_.size() != before) merge_static();
    return before - channels_.size();
  }
  void apply_boundaries() override { boundaries_.apply(grid_, ramp_); }
  void set_pressure_ramp(double fraction) override { ramp_ = fraction; }
  StepResult advance(std::size_t n, std::vector<LinkLoad>& per_particle) override {
    if (!particles_.empty()) move_walls_with_solids();
    const StepResult r = collide_stream(grid_, s_.update, cov_, particles_, link_loads_);
    sum_loads(cov_, link_loads_, n, per_particle);
    if (channel_drag_)
      add_channel_drag(grid_, cov_, channels_, grain_index_, particles_, s_.update.solid_weight(),
                       per_particle);
    return r;
  }
  FluidFields fields(const FieldWindow& w) const override {
    return compute_fields(grid_, cov_, particles_, s_.update.accel, s_.units, w);
  }
  void sample(const double p[3], double& rho, double u[3]) const override {
    rho = 0.0;
    u[0] = u[1] = u[2] = 0.0;
    const int n[3] = {grid_.nx, grid_.ny, grid_.nz};
    int i0[3];
    double t[3];
    for (int a = 0; a < 3; ++a) {
      const double c = std::clamp(p[a] - 0.5, 0.0, n[a] - 1.0);
      i0[a] = std::min(static_cast<int>(c), n[a] - 2);
      t[a] = c - i0[a];
    }
    for (int corner = 0; corner < 8; ++corner) {
      double w = 1.0;
      int ijk[3];
      for (int a = 0; a < 3; ++a) {
        const int bit = (corner >> a) & 1;
        ijk[a] = std::min(i0[a] + bit, n[a] - 1);
        w *= bit ? t[a] : 1.0 - t[a];
      }
      double r, v[3];
      cell_state(grid_, grid_.index(ijk[0], ijk[1], ijk[2]), s_.update.accel, r, v);
      rho += w * r;
      for (int a = 0; a < 3; ++a) u[a] += w * v[a];
    }
  }
  std::string locate_blowup() const override { return lbm::locate_blowup(grid_, s_.units.dx); }
  std::size_t boundary_links() const override { return boundaries_.links(); }
  std::size_t partially_saturated_cells() const override { return cov_.slot_cells.size(); }
  std::size_t asleep_cells() const override { return cov_.asleep_count; }
  void interior_fluid(std::vector<InteriorFluid>& out) const override {
    out.assign(particles_.size(), InteriorFluid{});
    for (const Link& l : cov_.links) {
      if (l.particle < 0) continue;
      const ParticleMotion& m = particles_[l.particle];
      const auto ijk = grid_.coords(l.cell);  // the cell's centre, from the particle's
      const double r[3] = {ijk[0] + 0.5 - m.x[0], ijk[1] + 0.5 - m.x[1], ijk[2] + 0.5 - m.x[2]};
      InteriorFluid& f = out[l.particle];
      f.mass += l.gamma;
      const double r2 = r[0] * r[0] + r[1] * r[1] + r[2] * r[2];
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b)
          f.inertia[a][b] += l.gamma * ((a == b ? r2 : 0.0) - r[a] * r[b]);
    }
  }
  void save(io::StateWriter& out) const override {
    out.tag("lattice");
    out.put(static_cast<std::uint64_t>(sizeof(T)));
    out.put(grid_.f);
  }
  void load(io::StateReader& in) override {
    in.tag("lattice");
    in.expect(sizeof(T), "bytes per population");
    const std::size_t size = grid_.f.size();
    in.get(grid_.f);
    if (grid_.f.size() != size)
      throw io::CheckpointError("checkpoint lattice has " + std::to_string(grid_.f.size()) +
                                " populations, the scene " + std::to_string(size));
    update_asleep(grid_, s_.dormancy, cov_, link_loads_, true);  // both copies from f
  }

 private:
  // Static solids plus the channels still closed, then the particles of the last imprint.
  void merge_static() {
    fixed_links_ = static_links_;
    for (const Channel& c : channels_)
      fixed_links_.insert(fixed_links_.end(), c.links.begin(), c.links.end());
    sort_static_links(fixed_links_);
    cov_.statics_changed = true;
    cover(grid_, fixed_links_, particles_, s_.sampling_depth, cov_);
    update_asleep(grid_, s_.dormancy, cov_, link_loads_, true);
    if (channel_drag_) index_grains();
  }
  // A wall link of a covered cell bounces as a wall that slides with the cell's solids (their
  // B-weighted velocity, less its component across the wall). The solid collision adds
  // -6 w_q rho e_q.v_s to the population that leaves the cell into the wall; a wall at rest
  // sends it back unchanged, so the term piled up while the solid slid and held it like a
  // spring of (2/3) rho per cell. Across the wall the term stays: a wall cannot move with a
  // solid that approaches it, and one that did drew the solid in, faster and faster.
  void move_walls_with_solids() {
    const SolidWeight weight = s_.update.solid_weight();
    for (const WallCell& wc : wall_cells_) {
      const std::int32_t s = cov_.slot[wc.cell];
      if (s < 0) continue;
      const CellWeight w = cell_weight(cov_, s, weight);
      const auto ijk = grid_.coords(wc.cell);
      const double centre[3] = {ijk[0] + 0.5, ijk[1] + 0.5, ijk[2] + 0.5};
      double u_cell[3] = {0.0, 0.0, 0.0};
      for (std::uint32_t k = cov_.begin[s]; k < cov_.begin[s + 1]; ++k) {
        if (cov_.links[k].particle < 0) continue;
        double v[3];
        link_solid_velocity(cov_.links[k], particles_, centre, v);
        const double b = w.share(cov_.links[k].gamma);
        for (int a = 0; a < 3; ++a) u_cell[a] += b * v[a];
      }
      double rho = 0.0;
      for (int q = 0; q < kQ; ++q) rho += grid_.f[q * grid_.cells + wc.cell];
      for (std::uint32_t k = wc.begin; k < wc.end; ++k) {
        const WallLink& l = wall_links_[k];
        double u[3];
        for (int a = 0; a < 3; ++a) u[a] = l.crossed >> a & 1 ? 0.0 : u_cell[a];
        const double eu = kE[l.q][0] * u[0] + kE[l.q][1] * u[1] + kE[l.q][2] * u[2];
        if (eu != 0.0) grid_.f[l.dst] += static_cast<T>(6.0 * kW[l.q] * rho * eu);
      }
    }
  }
  // The walls' links grouped by the cell they enter, so that move_walls_with_solids computes
  // each covered cell's solid velocity and density once, with the axes each link crosses
  // (from its ghost cell) found here once.
  void group_wall_links() {
    const std::vector<GhostLink>& links = boundaries_.wall_links();
    std::vector<std::uint32_t> order(links.size());
    std::iota(order.begin(), order.end(), 0u);
    std::stable_sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
      return links[a].cell < links[b].cell;
    });
    const int n[3] = {grid_.nx, grid_.ny, grid_.nz};
    for (const std::uint32_t i : order) {
      const GhostLink& l = links[i];
      const auto ghost = grid_.coords(l.dst % grid_.cells);
      std::uint8_t crossed = 0;
      for (int a = 0; a < 3; ++a)
        if (ghost[a] < 0 || ghost[a] >= n[a]) crossed |= static_cast<std::uint8_t>(1u << a);
      const auto at = static_cast<std::uint32_t>(wall_links_.size());
      if (wall_cells_.empty() || wall_cells_.back().cell != l.cell)
        wall_cells_.push_back({l.cell, at, at});
      wall_links_.push_back({l.dst, l.q, crossed});
      ++wall_cells_.back().end;
    }
  }
  void index_grains() {
    grain_index_.clear();
    for (const Channel& c : channels_) {
      std::array<int, 2> at{};
      for (int side = 0; side < 2; ++side) {
        const auto it = std::find(particle_ids_.begin(), particle_ids_.end(), c.grains[side]);
        if (it == particle_ids_.end())
          throw std::runtime_error("fluid: the channel of bond " + std::to_string(c.bond) +
                                   " joins particle " + std::to_string(c.grains[side]) +
                                   ", which SHAPES does not list");
        at[side] = static_cast<int>(it - particle_ids_.begin());
      }
      grain_index_.push_back(at);
    }
  }

  ModelSetup s_;
  Grid<T> grid_;
  Boundaries boundaries_;
  struct WallLink {
    std::size_t dst;
    int q;
    std::uint8_t crossed;  // bit a: the link crosses the faces of axis a
  };
  struct WallCell {
    std::size_t cell;
    std::uint32_t begin, end;  // its links in wall_links_
  };
  std::vector<WallLink> wall_links_;
  std::vector<WallCell> wall_cells_;
  std::vector<Link> static_links_;
  std::vector<Channel> channels_;
  std::vector<Link> fixed_links_;  // static_links_ plus the closed channels
  bool channel_drag_ = false;
  std::vector<int> particle_ids_;                // for channel_drag_
  std::vector<std::array<int, 2>> grain_index_;  // per channel, its grains' indices
  std::vector<ParticleMotion> particles_;
  Coverage cov_;
  std::vector<LinkLoad> link_loads_;
  double ramp_ = 1.0;
};

SignedDistance static_distance(const StaticSolidSpec& s, double dx) {
  if (s.shape == "sphere") {
    const double c[3] = {s.centre[0] / dx, s.centre[1] / dx, s.centre[2] / dx}, r = s.radius / dx;
    return [=](const double p[3]) {
      return std::sqrt((p[0] - c[0]) * (p[0] - c[0]) + (p[1] - c[1]) * (p[1] - c[1]) +
                       (p[2] - c[2]) * (p[2] - c[2])) -
             r;
    };
  }
  const double lo[3] = {s.min[0] / dx, s.min[1] / dx, s.min[2] / dx};
  const double hi[3] = {s.max[0] / dx, s.max[1] / dx, s.max[2] / dx};
  return [=](const double p[3]) {  // exact box distance, negative inside
    double out = 0.0, in = -1e300;
    for (int a = 0; a < 3; ++a) {
      const double d = std::max(lo[a] - p[a], p[a] - hi[a]);
      out += d > 0.0 ? d * d : 0.0;
      in = std::max(in, d);
    }
    return out > 0.0 ? std::sqrt(out) : in;
  };
}

}  // namespace

ModelSetup model_setup(const FluidScene& scene) {
  const auto& f = scene.fluid;
  ModelSetup s;
  s.cells = f.cells;
  s.units = scene::LatticeUnits{f.dx, scene.run.dt, f.density};
  s.update.collision = f.collision;
  s.update.tau = f.tau;
  s.update.weight_is_fraction = f.weight_is_fraction;
  s.update.solid_operator = f.solid_operator;
  for (int a = 0; a < 3; ++a) s.update.accel[a] = s.units.accel(f.body_force[a]);
  for (int i = 0; i < 6; ++i) s.boundaries.faces[i] = f.faces[i];
  for (const auto& in : f.inlets)
    s.boundaries.regions.push_back(
        FaceRegion{in.face, {in.lo[0], in.lo[1]}, {in.hi[0], in.hi[1]}, in.condition});
  s.sampling_depth = f.sampling_depth;
  s.single_precision = f.precision == "single";
  s.dormancy.which = f.solid_interiors;
  for (int a = 0; a < 3; ++a)
    s.dormancy.wrap[a] = std::holds_alternative<Periodic>(f.faces[2 * a]) &&
                         std::holds_alternative<Periodic>(f.faces[2 * a + 1]);
  for (const auto& solid : f.solids)
    s.static_solids.emplace_back(static_distance(solid, f.dx), solid.gamma);
  return s;
}

std::unique_ptr<FluidModel> make_model(const ModelSetup& setup) {
  if (setup.single_precision) return std::make_unique<Model<float>>(setup);
  return std::make_unique<Model<double>>(setup);
}

}  // namespace porefrac::lbm
