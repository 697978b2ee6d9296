// porefrac_channel_accuracy: how well the hydrofracturing scene's channels carry flow, against
// references of their own, over the settings that trade accuracy for time. Prints CSV rows:
//   open,COLLISION,TAU,W,OFFSET,ERROR    open channel (a broken bond) of W cells, its faces
//                                        OFFSET cells off the cell faces, flux / cubic law - 1
//   network,COLLISION,TAU,GAMMA,ERROR    intact sample of fixed grains, flow / Kirchhoff - 1
// usage: porefrac_channel_accuracy [--quick]   (launch/accuracy_cost.sh runs it; about a minute)
#include <cstdio>
#include <cstring>
#include <string>
#include <utility>
#include <vector>

#include "channel_flux.hpp"
#include "channel_network.hpp"

namespace {

using namespace porefrac;

struct Operator {
  const char* name;
  lbm::Collision c;
};

}  // namespace

int main(int argc, char** argv) {
  const bool quick = argc == 2 && std::strcmp(argv[1], "--quick") == 0;
  if (argc > 2 || (argc == 2 && !quick)) {
    std::fprintf(stderr, "usage: porefrac_channel_accuracy [--quick]\n");
    return 2;
  }
  const std::vector<Operator> ops = {
      {"bgk", lbm::Bgk{}}, {"trt 0.1875", lbm::Trt{3.0 / 16.0}}, {"trt 0.11", lbm::Trt{0.11}}};
  const std::vector<double> taus =
      quick ? std::vector<double>{0.55} : std::vector<double>{0.55, 0.8, 1.0};
  const std::vector<int> widths =
      quick ? std::vector<int>{3, 6} : std::vector<int>{2, 3, 4, 6, 8, 12};
  const std::vector<double> offsets = {0.0, 0.25, 0.5};
  std::printf("kind,collision,tau,size,offset,error\n");
  for (const Operator& op : ops)
    for (double tau : taus)
      for (int w : widths)
        for (double off : offsets) {
          const checks::ChannelFlux r = checks::open_channel_flux(op.c, tau, 2.0 + off, w);
          std::printf("open,%s,%.2f,%d,%.2f,%.6f\n", op.name, tau, w, off, r.q / r.q_exact - 1.0);
          std::fflush(stdout);
        }
  const dem::SampleMesh m = checks::network_sample();
  const auto grains = dem::make_grains(m, checks::kNetworkRadius);
  const std::vector<std::pair<double, double>> cases =
      quick ? std::vector<std::pair<double, double>>{{0.8, 0.55}}
            : std::vector<std::pair<double, double>>{{0.8, 0.55}, {0.5, 0.8}};
  for (const Operator& op : ops)
    for (auto [gamma, tau] : cases) {
      const double q_net = checks::network_flow(m, (checks::kNetworkRhoIn - 1.0) / 3.0, gamma, tau);
      const double q_lbm = checks::lattice_network_flow(m, grains, gamma, tau, op.c);
      std::printf("network,%s,%.2f,%.1f,,%.6f\n", op.name, tau, gamma, q_lbm / q_net - 1.0);
      std::fflush(stdout);
    }
  return 0;
}
