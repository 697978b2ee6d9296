#pragma once
// The solid's outgoing messages: SHAPES and BONDS once, KINEMATICS and FAILURE per step.
#include <cstdint>
#include <vector>

#include "model.hpp"
#include "porefrac/bonds_t.hpp"
#include "porefrac/failure_t.hpp"
#include "porefrac/kinematics_t.hpp"
#include "porefrac/shapes_t.hpp"

namespace porefrac::dem {

// exchange: shapes_t::LOADS | shapes_t::BONDS as the solid will use them; speed_scale in m/s.
porefrac::shapes_t make_shapes(std::int64_t run_id, const Bodies& b, std::int8_t exchange,
                               double speed_scale);
porefrac::bonds_t make_bonds(std::int64_t run_id, const Bodies& b, const Bonds& bonds);
porefrac::kinematics_t make_kinematics(std::int64_t run_id, std::int64_t step, const Bodies& b,
                                       const std::vector<std::int32_t>& broken);
porefrac::failure_t make_failures(std::int64_t run_id, std::int64_t step,
                                  const std::vector<BreakEvent>& events);

}  // namespace porefrac::dem
