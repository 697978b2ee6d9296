// An intact sample with fixed grains conducts as its channel network predicts
// (checks/channel_network.hpp: the network, solved independently of the lattice).
#include <gtest/gtest.h>

#include <cstdio>

#include "channel_network.hpp"

using namespace porefrac;
using namespace porefrac::checks;

// Measured: 7.1 % above the network at gamma 0.5, tau 0.8 and 1.0 % at the seed's gamma 0.8,
// tau 0.55. The network neglects the junctions (zero-resistance nodes, channels the full edge
// length) and the partly covered cells at the grains' faces; both add conductance, the more so
// the wider the Brinkman layer d (0.52 cells at gamma 0.5, tau 0.8; 0.23 at the seed's values).
TEST(ChannelNetwork, IntactSampleConductsAsItsKirchhoffNetwork) {
  const dem::SampleMesh m = network_sample();
  const auto grains = dem::make_grains(m, kNetworkRadius);
  for (auto [gamma, tau] : {std::pair{0.5, 0.8}, std::pair{0.8, 0.55}}) {
    const double q_net = network_flow(m, (kNetworkRhoIn - 1.0) / 3.0, gamma, tau);
    const double q_lbm = lattice_network_flow(m, grains, gamma, tau);
    std::printf(
        "%zu elements, %d channels, gamma %.1f, tau %.2f: lattice flow %.6g, network %.6g "
        "(ratio %.4f)\n",
        m.triangles.size(), m.interior_edges(), gamma, tau, q_lbm, q_net, q_lbm / q_net);
    EXPECT_GT(q_lbm, q_net);
    EXPECT_LT(q_lbm / q_net, 1.10) << "gamma " << gamma << " tau " << tau;
  }
}
