#pragma once
// Parts of the [fluid] table with their own sub-tables: boundaries, inlets, probes and
// static solids.
#include "scene/fluid_spec.hpp"

namespace porefrac::lbm {

// Conditions are read into lattice units (each converts its own keys).
void read_boundaries(const scene::TableReader& t, const scene::LatticeUnits& units,
                     const scene::DomainSpec& domain, FluidSpec& f);
void read_probes(const scene::TableReader& t, const scene::RunSpec& run,
                 const scene::DomainSpec& domain, FluidSpec& f);
void read_static_solids(const scene::TableReader& t, FluidSpec& f);

}  // namespace porefrac::lbm
