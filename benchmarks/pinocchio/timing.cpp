// Pinocchio's side of benchmarks/pinocchio.py: the Panda of arm/urdf with the
// fingers fixed, the same state as arm/examples/timing.rs, each algorithm
// timed over ROUNDS batches of BATCH calls; prints one line per algorithm,
// "name median_ns_per_call", for the script to put beside ours.
// `timing panda.urdf --only NAME CALLS` runs one of them CALLS times,
// untimed, for callgrind (as arm_timing --only does).
// Built by the script against the `pin` wheel's headers and libraries
// (the algorithms instantiated here, at -O3; only the URDF parser is the
// wheel's library).
#include <pinocchio/algorithm/aba.hpp>
#include <pinocchio/algorithm/crba.hpp>
#include <pinocchio/algorithm/joint-configuration.hpp>
#include <pinocchio/algorithm/kinematics.hpp>
#include <pinocchio/algorithm/model.hpp>
#include <pinocchio/algorithm/rnea.hpp>
#include <pinocchio/parsers/urdf.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace pin = pinocchio;
using Clock = std::chrono::steady_clock;

template <class T> inline void keep(T const &value) {
  asm volatile("" : : "r,m"(value) : "memory");
}

static int ROUNDS = 31;
static int BATCH = 2000;

static std::string ONLY;
static long CALLS = 0;

template <class F> double median_ns(F &&call);

// times `call` and prints its line, or with --only runs the named one
template <class F> void report(const char *name, F &&call) {
  if (!ONLY.empty()) {
    if (ONLY == name)
      for (long i = 0; i < CALLS; ++i) call();
    return;
  }
  std::printf("%s %.1f\n", name, median_ns(call));
}

template <class F> double median_ns(F &&call) {
  for (int i = 0; i < BATCH; ++i) call();  // warm up
  std::vector<double> per_call;
  for (int r = 0; r < ROUNDS; ++r) {
    auto start = Clock::now();
    for (int i = 0; i < BATCH; ++i) call();
    auto ns = std::chrono::duration<double, std::nano>(Clock::now() - start).count();
    per_call.push_back(ns / BATCH);
  }
  std::sort(per_call.begin(), per_call.end());
  return per_call[per_call.size() / 2];
}

int main(int argc, char **argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s panda.urdf [rounds batch]\n", argv[0]);
    return 2;
  }
  std::string only;
  long calls = 0;
  if (argc >= 4 && std::string(argv[2]) == "--only") {
    only = argv[3];
    calls = argc >= 5 ? std::atol(argv[4]) : 10000;
  } else if (argc >= 4) {
    ROUNDS = std::atoi(argv[2]);
    BATCH = std::atoi(argv[3]);
  }
  pin::Model full;
  pin::urdf::buildModel(argv[1], full);
  // the fingers held at 0, as arm::panda does
  std::vector<pin::JointIndex> fixed{full.getJointId("panda_finger_joint1"),
                                     full.getJointId("panda_finger_joint2")};
  pin::Model model = pin::buildReducedModel(full, fixed, pin::neutral(full));
  model.gravity.linear(Eigen::Vector3d(0.0, 0.0, -9.81));
  if (model.nq != 7) {
    std::fprintf(stderr, "expected 7 joints, got %d\n", model.nq);
    return 1;
  }
  pin::Data data(model);
  ONLY = only;
  CALLS = calls;

  // the state of arm/examples/timing.rs (and arm/benches/arm.rs)
  const double ready[7] = {0.0, -0.7853981633974483, 0.0, -2.356194490192345,
                           0.0, 1.5707963267948966, 0.7853981633974483};
  Eigen::VectorXd q(7), v(7), tau(7), a(7);
  for (int i = 0; i < 7; ++i) {
    q[i] = ready[i] + 0.1;
    v[i] = 0.3 - 0.1 * i;
    tau[i] = 1.0;
    a[i] = 0.2 * i - 0.5;
  }

  report("kinematics", [&] {
                pin::forwardKinematics(model, data, q);
                keep(data.oMi[7]);
              });
  report("aba", [&] {
                keep(pin::aba(model, data, q, v, tau));
              });
  report("crba", [&] {
                keep(pin::crba(model, data, q));
              });
  report("rnea", [&] {
                keep(pin::rnea(model, data, q, v, a));
              });
  report("coriolis", [&] {
                keep(pin::computeCoriolisMatrix(model, data, q, v));
              });
  report("gravity", [&] {
                keep(pin::computeGeneralizedGravity(model, data, q));
              });
  // the arm's 1 ms step: 10 classical RK4 sub-steps of 0.1 ms, the torque
  // held (revolute joints: q integrates by addition)
  Eigen::VectorXd qs = q, vs = v;
  report("step_1ms", [&] {
                const double h = 1e-4;
                Eigen::VectorXd q0 = q, v0 = v;
                for (int s = 0; s < 10; ++s) {
                  Eigen::VectorXd k1v = pin::aba(model, data, q0, v0, tau);
                  Eigen::VectorXd q1 = q0 + v0 * (h / 2), v1 = v0 + k1v * (h / 2);
                  Eigen::VectorXd k2v = pin::aba(model, data, q1, v1, tau);
                  Eigen::VectorXd q2 = q0 + v1 * (h / 2), v2 = v0 + k2v * (h / 2);
                  Eigen::VectorXd k3v = pin::aba(model, data, q2, v2, tau);
                  Eigen::VectorXd q3 = q0 + v2 * h, v3 = v0 + k3v * h;
                  Eigen::VectorXd k4v = pin::aba(model, data, q3, v3, tau);
                  q0 += (v0 + 2 * v1 + 2 * v2 + v3) * (h / 6);
                  v0 += (k1v + 2 * k2v + 2 * k3v + k4v) * (h / 6);
                }
                qs = q0;
                vs = v0;
                keep(qs);
                keep(vs);
              });
  if (!ONLY.empty()) return 0;
  // a check that both sides computed the same arm: the 1 ms step's end
  std::printf("check_q1 %.17g\n", qs[0]);
  std::printf("check_M00 %.17g\n", (pin::crba(model, data, q), data.M(0, 0)));
  return 0;
}
