// The host structure the absorber tests share: the BRIEF's engine mount, 5000 kg on
// 48 MN/m (15.6 Hz), with a stated structural damping ratio.
#pragma once
#include "tva/host.hpp"

namespace zg::test {

inline tva::HostStructure engine_host(double zeta = 0.01) {
  tva::HostStructure h;
  h.m = 5000;
  h.k = 4.8e7;
  h.zeta = zeta;
  return h;
}

}  // namespace zg::test
