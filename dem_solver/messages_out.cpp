#include "messages_out.hpp"

namespace porefrac::dem {
namespace {

std::vector<double> row(const Vec3& v) {
  return {v[0], v[1], v[2]};
}

}  // namespace

porefrac::shapes_t make_shapes(std::int64_t run_id, const Bodies& b, std::int8_t exchange,
                               double speed_scale) {
  porefrac::shapes_t s;
  s.run_id = run_id;
  s.exchange = exchange;
  s.speed_scale = speed_scale;
  s.n = static_cast<std::int32_t>(b.size());
  s.id = b.id;
  s.radius = b.radius;
  for (std::size_t i = 0; i < b.size(); ++i) {
    if (b.is_sphere(i)) {
      s.kind.push_back(porefrac::shapes_t::SPHERE);
      s.n_vertices.push_back(0);
      s.n_faces.push_back(0);
      continue;
    }
    const Polyhedron& p = b.shapes[b.shape[i]];
    s.kind.push_back(porefrac::shapes_t::SPHEROPOLYHEDRON);
    s.n_vertices.push_back(static_cast<std::int32_t>(p.vertices.size()));
    s.n_faces.push_back(static_cast<std::int32_t>(p.faces.size()));
    for (const auto& v : p.vertices) s.vertices.push_back(row(v));
    for (const auto& f : p.faces) {
      s.face_data.push_back(static_cast<std::int32_t>(f.size()));
      s.face_data.insert(s.face_data.end(), f.begin(), f.end());
    }
  }
  s.total_vertices = static_cast<std::int32_t>(s.vertices.size());
  s.face_data_size = static_cast<std::int32_t>(s.face_data.size());
  return s;
}

porefrac::bonds_t make_bonds(std::int64_t run_id, const Bodies& b, const Bonds& bonds) {
  porefrac::bonds_t m;
  m.run_id = run_id;
  m.n = static_cast<std::int32_t>(bonds.size());
  m.id = bonds.id;
  m.face_a = bonds.face_a;
  m.face_b = bonds.face_b;
  m.area = bonds.area;
  m.gap = bonds.gap;
  for (std::size_t k = 0; k < bonds.size(); ++k) {
    m.particle_a.push_back(b.id[bonds.a[k]]);
    m.particle_b.push_back(b.id[bonds.b[k]]);
    m.centre.push_back(row(bonds.centre0[k]));
    m.normal.push_back(row(bonds.normal0[k]));
    m.intact.push_back(bonds.intact[k] ? 1 : 0);
  }
  m.n_pieces = static_cast<std::int32_t>(bonds.pieces.size());
  for (const ChannelPiece& p : bonds.pieces) {
    m.piece_bond.push_back(p.bond);
    std::vector<double> xy;
    for (const Vec2& c : p.xy) xy.insert(xy.end(), {c.x(), c.y()});
    m.piece_xy.push_back(xy);
    m.piece_z.push_back({p.z_low, p.z_high});
  }
  return m;
}

porefrac::kinematics_t make_kinematics(std::int64_t run_id, std::int64_t step, const Bodies& b,
                                       const std::vector<std::int32_t>& broken) {
  porefrac::kinematics_t k;
  k.run_id = run_id;
  k.step = step;
  k.n = static_cast<std::int32_t>(b.size());
  k.id = b.id;
  for (std::size_t i = 0; i < b.size(); ++i) {
    k.position.push_back(row(b.x[i]));
    k.velocity.push_back(row(b.v[i]));
    k.omega.push_back(row(b.omega[i]));
    k.orientation.push_back({b.q[i].w(), b.q[i].x(), b.q[i].y(), b.q[i].z()});
  }
  k.n_broken = static_cast<std::int32_t>(broken.size());
  k.broken = broken;
  return k;
}

porefrac::failure_t make_failures(std::int64_t run_id, std::int64_t step,
                                  const std::vector<BreakEvent>& events) {
  porefrac::failure_t f;
  f.run_id = run_id;
  f.step = step;
  f.n = static_cast<std::int32_t>(events.size());
  for (const auto& e : events) {
    porefrac::failure_event_t m;
    m.bond = e.bond;
    m.particle_a = e.a;
    m.particle_b = e.b;
    m.time = e.time;
    for (int a = 0; a < 3; ++a) m.position[a] = e.position[a];
    m.eps_n = e.eps_n;
    m.eps_t = e.eps_t;
    m.mode = e.shear ? porefrac::failure_event_t::SHEAR : porefrac::failure_event_t::TENSILE;
    f.events.push_back(m);
  }
  return f;
}

}  // namespace porefrac::dem
