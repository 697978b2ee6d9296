#pragma once
// An intact sample with fixed grains and the channel network that predicts its conductance. The
// network is solved independently of the lattice: nodes are the mesh vertices, each bonded edge
// a slot of width 2R and the edge's length filled with the channel's Brinkman medium
// (permeability k = nu / (2 B), tests/lbm/porous_test.cpp), whose flux between walls is
// q = (k / mu) grad p w [1 - (2 d / w) tanh(w / (2 d))], d = sqrt(k) (Brinkman's slot);
// Kirchhoff's law at every vertex gives the pressures and the flow rate. Lattice units,
// pseudo-2D (one periodic layer in z), a 60 x 40 cell sample. Used by the tests
// (tests/integration/channel_network_test.cpp) and the accuracy sweep (channel_accuracy.cpp).
#include <vector>

#include "lbm_model.hpp"
#include "sample/grains.hpp"

namespace porefrac::checks {

inline constexpr int kNetworkNx = 60, kNetworkNy = 40;
inline constexpr double kNetworkRadius = 2.0, kNetworkRhoIn = 1.003;

// The sample: the 60 x 40 rectangle meshed with elements of about 16 cells.
dem::SampleMesh network_sample();

// Flow rate of the network with vertices at x = 0 held at p_in and at x = kNetworkNx at 0.
double network_flow(const dem::SampleMesh& m, double p_in, double gamma, double tau);

// The grains' cores as fixed upright prisms, and the bonds' channels (solid fraction gamma), on
// the lattice, between pressures rho = kNetworkRhoIn and 1: the steady flow rate.
double lattice_network_flow(const dem::SampleMesh& m, const std::vector<dem::Grain>& grains,
                            double gamma, double tau, const lbm::Collision& c = lbm::Bgk{});

}  // namespace porefrac::checks
