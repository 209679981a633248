// Pinocchio C++ timings on the states robofmu's criterion bench writes
// (target/bench/states_<name>.txt), so both sides time the same model and inputs.
//
// Usage: bench_pinocchio [--batches N] [--reps R] [--only ALGORITHM,...] STATES_FILE...
// Prints one line per (robot, algorithm): `<name>/<algorithm> <median ns per call>`,
// where <name> comes from the file name states_<name>.txt. Diagnostics go to stderr.
// crba and aba also print `_local` and `_world` lines, one per Pinocchio Convention.
// --only times the named algorithms alone (rnea, crba, coriolis, gravity, aba, fk,
// jacobian), so that a caller can pair each with its robofmu run.
//
// Each batch runs R passes over the states (64 * R calls); the reported figure is the
// median over N batches, after one warm-up pass of N / 4 batches.

#include <pinocchio/algorithm/aba.hpp>
#include <pinocchio/algorithm/crba.hpp>
#include <pinocchio/algorithm/frames.hpp>
#include <pinocchio/algorithm/joint-configuration.hpp>
#include <pinocchio/algorithm/kinematics.hpp>
#include <pinocchio/algorithm/model.hpp>
#include <pinocchio/algorithm/rnea.hpp>
#include <pinocchio/multibody.hpp>
#include <pinocchio/parsers/urdf.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace pin = pinocchio;

namespace
{

  struct StatesFile
  {
    std::string name;
    std::string urdf;
    std::string tip;
    std::vector<std::string> joints;
    // One row per state: q, qd, qdd, tau, each of length joints.size().
    std::vector<std::vector<double>> rows;
  };

  std::string robot_name(const std::string & path)
  {
    std::string base = path.substr(path.find_last_of('/') + 1);
    const std::string prefix = "states_", suffix = ".txt";
    if (base.rfind(prefix, 0) == 0)
      base = base.substr(prefix.size());
    if (base.size() > suffix.size() && base.compare(base.size() - suffix.size(), suffix.size(), suffix) == 0)
      base = base.substr(0, base.size() - suffix.size());
    return base;
  }

  StatesFile read_states(const std::string & path)
  {
    std::ifstream in(path);
    if (!in)
      throw std::runtime_error("cannot open " + path);
    StatesFile f;
    f.name = robot_name(path);
    std::string line;
    while (std::getline(in, line))
    {
      std::istringstream ls(line);
      std::string key;
      if (!(ls >> key))
        continue;
      if (key == "urdf")
      {
        // The path may contain spaces: take the rest of the line.
        std::getline(ls >> std::ws, f.urdf);
      }
      else if (key == "tip")
        ls >> f.tip;
      else if (key == "joints")
      {
        std::string j;
        while (ls >> j)
          f.joints.push_back(j);
      }
      else if (key == "state")
      {
        std::vector<double> row;
        double x;
        while (ls >> x)
          row.push_back(x);
        f.rows.push_back(row);
      }
      else
        throw std::runtime_error(path + ": unknown line key '" + key + "'");
    }
    const std::size_t n = f.joints.size();
    if (f.urdf.empty() || f.tip.empty() || n == 0 || f.rows.empty())
      throw std::runtime_error(path + ": needs urdf, tip, joints and state lines");
    for (const auto & row : f.rows)
      if (row.size() != 4 * n)
        throw std::runtime_error(
          path + ": a state line has " + std::to_string(row.size()) + " numbers, expected "
          + std::to_string(4 * n));
    return f;
  }

  // The URDF model with every movable joint outside the chain locked at neutral (= 0).
  pin::Model reduced_chain_model(const StatesFile & f)
  {
    pin::Model full;
    pin::urdf::buildModel(f.urdf, full);

    for (const auto & j : f.joints)
      if (!full.existJointName(j))
        throw std::runtime_error(f.name + ": joint '" + j + "' not in " + f.urdf);

    std::vector<pin::JointIndex> to_lock;
    for (pin::JointIndex i = 1; i < (pin::JointIndex)full.njoints; ++i)
      if (std::find(f.joints.begin(), f.joints.end(), full.names[i]) == f.joints.end())
        to_lock.push_back(i);

    pin::Model model = pin::buildReducedModel(full, to_lock, pin::neutral(full));

    // Joint order must match the file's so that q, qd, ... line up index by index.
    bool same = (std::size_t)(model.njoints - 1) == f.joints.size();
    for (std::size_t k = 0; same && k < f.joints.size(); ++k)
      same = model.names[k + 1] == f.joints[k];
    if (!same)
    {
      std::string got;
      for (int i = 1; i < model.njoints; ++i)
        got += " " + model.names[i];
      throw std::runtime_error(f.name + ": reduced model joint order differs from file:" + got);
    }
    for (int i = 1; i < model.njoints; ++i)
    {
      const auto & jm = model.joints[i];
      if (jm.nv() != 1 || (jm.nq() != 1 && jm.nq() != 2))
        throw std::runtime_error(f.name + ": joint '" + model.names[i] + "' is not 1-DoF");
    }
    if (!model.existBodyName(f.tip))
      throw std::runtime_error(f.name + ": tip link '" + f.tip + "' not in " + f.urdf);
    return model;
  }

  struct State
  {
    Eigen::VectorXd q, v, a, tau;
  };

  // Pinocchio's q layout: continuous joints (nq = 2) hold (cos, sin) of the angle.
  std::vector<State> pinocchio_states(const pin::Model & model, const StatesFile & f)
  {
    const int n = model.nv;
    std::vector<State> states;
    for (const auto & row : f.rows)
    {
      State s;
      s.q.resize(model.nq);
      for (int i = 1; i < model.njoints; ++i)
      {
        const auto & jm = model.joints[i];
        const double angle = row[jm.idx_v()];
        if (jm.nq() == 2)
        {
          s.q[jm.idx_q()] = std::cos(angle);
          s.q[jm.idx_q() + 1] = std::sin(angle);
        }
        else
          s.q[jm.idx_q()] = angle;
      }
      s.v = Eigen::Map<const Eigen::VectorXd>(row.data() + n, n);
      s.a = Eigen::Map<const Eigen::VectorXd>(row.data() + 2 * n, n);
      s.tau = Eigen::Map<const Eigen::VectorXd>(row.data() + 3 * n, n);
      states.push_back(s);
    }
    return states;
  }

  struct Timing
  {
    int batches = 41;
    int reps = 200;
    // Empty: every algorithm.
    std::set<std::string> only;

    bool times(const std::string & algorithm) const
    {
      return only.empty() || only.count(algorithm) > 0;
    }
  };

  const std::set<std::string> algorithms = {
    "rnea", "crba", "coriolis", "gravity", "aba", "fk", "jacobian"};

  // Median over batches of ns per call. `call(state_index)` returns one number of the
  // output, summed into `checksum` so that no call can be optimised away.
  template<typename Call>
  double median_ns(const Timing & t, std::size_t n_states, double & checksum, Call call)
  {
    using clock = std::chrono::steady_clock;
    double sum = 0.0;
    for (int b = 0; b < std::max(1, t.batches / 4); ++b)
      for (int r = 0; r < t.reps; ++r)
        for (std::size_t s = 0; s < n_states; ++s)
          sum += call(s);

    std::vector<double> per_call;
    per_call.reserve(t.batches);
    for (int b = 0; b < t.batches; ++b)
    {
      const auto t0 = clock::now();
      for (int r = 0; r < t.reps; ++r)
        for (std::size_t s = 0; s < n_states; ++s)
          sum += call(s);
      const auto t1 = clock::now();
      per_call.push_back(
        std::chrono::duration<double, std::nano>(t1 - t0).count() / double(t.reps * n_states));
    }
    checksum += sum;
    std::sort(per_call.begin(), per_call.end());
    const std::size_t m = per_call.size();
    return m % 2 ? per_call[m / 2] : 0.5 * (per_call[m / 2 - 1] + per_call[m / 2]);
  }

  void bench_robot(const std::string & path, const Timing & t)
  {
    const StatesFile f = read_states(path);
    const pin::Model model = reduced_chain_model(f);
    pin::Data data(model);
    const std::vector<State> st = pinocchio_states(model, f);
    const std::size_t ns = st.size();
    const int n = model.nv;
    const pin::FrameIndex tip = model.getFrameId(f.tip, pin::BODY);

    // Model agreement check: only meaningful when the file's tau is RNEA(q, qd, qdd).
    double rnea_gap = 0.0;
    for (const auto & s : st)
      rnea_gap = std::max(
        rnea_gap, (pin::rnea(model, data, s.q, s.v, s.a) - s.tau).lpNorm<Eigen::Infinity>());
    std::fprintf(
      stderr, "%s: %d joints, %zu states, max |rnea(q,qd,qdd) - tau| = %.3g\n", f.name.c_str(), n,
      ns, rnea_gap);

    Eigen::Matrix<double, 6, Eigen::Dynamic> J = Eigen::Matrix<double, 6, Eigen::Dynamic>::Zero(6, n);
    double checksum = 0.0;
    auto report = [&](const char * algorithm, double ns_per_call) {
      std::printf("%s/%s %.2f\n", f.name.c_str(), algorithm, ns_per_call);
      std::fflush(stdout);
    };
    // Neither convention wins everywhere (LOCAL crba skips the centroidal and Jacobian
    // by-products of WORLD): time both, report each, and `<algorithm>` as the faster.
    auto report_fastest = [&](const std::string & algorithm, double local_ns, double world_ns) {
      report((algorithm + "_local").c_str(), local_ns);
      report((algorithm + "_world").c_str(), world_ns);
      report(algorithm.c_str(), std::min(local_ns, world_ns));
    };

    if (t.times("rnea"))
      report("rnea", median_ns(t, ns, checksum, [&](std::size_t i) {
               return pin::rnea(model, data, st[i].q, st[i].v, st[i].a)[i % n];
             }));
    // data.M holds the upper triangle only; (0, n-1) is always written.
    if (t.times("crba"))
      report_fastest(
        "crba", median_ns(t, ns, checksum, [&](std::size_t i) {
          return pin::crba(model, data, st[i].q, pin::Convention::LOCAL)(0, n - 1);
        }),
        median_ns(t, ns, checksum, [&](std::size_t i) {
          return pin::crba(model, data, st[i].q, pin::Convention::WORLD)(0, n - 1);
        }));
    if (t.times("coriolis"))
      report("coriolis", median_ns(t, ns, checksum, [&](std::size_t i) {
               return pin::computeCoriolisMatrix(model, data, st[i].q, st[i].v)(i % n, n - 1);
             }));
    if (t.times("gravity"))
      report("gravity", median_ns(t, ns, checksum, [&](std::size_t i) {
               return pin::computeGeneralizedGravity(model, data, st[i].q)[i % n];
             }));
    if (t.times("aba"))
      report_fastest(
        "aba", median_ns(t, ns, checksum, [&](std::size_t i) {
          return pin::aba(model, data, st[i].q, st[i].v, st[i].tau, pin::Convention::LOCAL)[i % n];
        }),
        median_ns(t, ns, checksum, [&](std::size_t i) {
          return pin::aba(model, data, st[i].q, st[i].v, st[i].tau, pin::Convention::WORLD)[i % n];
        }));
    if (t.times("fk"))
      report("fk", median_ns(t, ns, checksum, [&](std::size_t i) {
               pin::forwardKinematics(model, data, st[i].q);
               return pin::updateFramePlacement(model, data, tip).translation()[i % 3];
             }));
    if (t.times("jacobian"))
      report("jacobian", median_ns(t, ns, checksum, [&](std::size_t i) {
               pin::computeFrameJacobian(model, data, st[i].q, tip, pin::LOCAL_WORLD_ALIGNED, J);
               return J(i % 6, n - 1);
             }));

    std::fprintf(stderr, "%s: checksum %.17g\n", f.name.c_str(), checksum);
  }

  int positive_int(const char * flag, const char * value)
  {
    char * end = nullptr;
    const long x = value ? std::strtol(value, &end, 10) : 0;
    if (!value || *end != '\0' || x <= 0)
      throw std::runtime_error(std::string(flag) + " needs a positive integer");
    return (int)x;
  }

} // namespace

int main(int argc, char ** argv)
{
  try
  {
    Timing t;
    std::vector<std::string> files;
    for (int k = 1; k < argc; ++k)
    {
      const std::string arg = argv[k];
      if (arg == "--batches")
        t.batches = positive_int("--batches", k + 1 < argc ? argv[++k] : nullptr);
      else if (arg == "--reps")
        t.reps = positive_int("--reps", k + 1 < argc ? argv[++k] : nullptr);
      else if (arg == "--only")
      {
        if (k + 1 >= argc)
          throw std::runtime_error("--only needs a comma-separated list of algorithms");
        std::stringstream list(argv[++k]);
        for (std::string name; std::getline(list, name, ',');)
        {
          if (!algorithms.count(name))
            throw std::runtime_error(
              "--only: unknown algorithm '" + name +
              "' (rnea, crba, coriolis, gravity, aba, fk, jacobian)");
          t.only.insert(name);
        }
      }
      else if (arg == "-h" || arg == "--help")
      {
        std::printf(
          "usage: %s [--batches N] [--reps R] [--only ALGORITHM,...] STATES_FILE...\n", argv[0]);
        return 0;
      }
      else
        files.push_back(arg);
    }
    if (files.empty())
      throw std::runtime_error("no states file given (see --help)");
    for (const auto & path : files)
      bench_robot(path, t);
  }
  catch (const std::exception & e)
  {
    std::fprintf(stderr, "bench_pinocchio: %s\n", e.what());
    return 1;
  }
  return 0;
}
