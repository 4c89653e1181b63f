#include "scenarios/bench.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>

#include "core/backend.hpp"
#include "core/format.hpp"
#include "core/log.hpp"
#include "lbm/solver.hpp"

namespace gyro::scenarios {

using Clock = std::chrono::steady_clock;

namespace {
/// The shortest wall time of body(r) over r = 0 … 9.
template <class F>
double best_of_ten(F body) {
  double best = 1e30;
  for (int r = 0; r < 10; ++r) {
    const auto t0 = Clock::now();
    body(r);
    best = std::min(best, std::chrono::duration<double>(Clock::now() - t0).count());
  }
  return best;
}
}  // namespace

double measure_copy_bandwidth_gb_s(int threads) {
  omp_set_num_threads(threads);
  const core::Index n = core::Index(64) << 20;  // 64 Mi floats = 256 MiB per array
  core::Buffer<float, core::Host> a(n), b(n);
  float* pa = a.data();
  float* pb = b.data();
#pragma omp parallel for schedule(static)
  for (core::Index i = 0; i < n; ++i) pa[i] = 1.0f, pb[i] = 0.0f;
  const double best = best_of_ten([&](int) {
#pragma omp parallel for simd schedule(static)
    for (core::Index i = 0; i < n; ++i) pb[i] = pa[i];
  });
  if (pb[n / 2] != 1.0f) std::abort();  // keeps the copy observable
  return 2.0 * double(n) * sizeof(float) / best * 1e-9;
}

double measure_update_bandwidth_gb_s(int threads) {
  omp_set_num_threads(threads);
  const core::Index n = core::Index(128) << 20;  // 128 Mi floats = 512 MiB, the copy's footprint
  core::Buffer<float, core::Host> a(n);
  float* pa = a.data();
#pragma omp parallel for schedule(static)
  for (core::Index i = 0; i < n; ++i) pa[i] = 1.0f;
  // alternately ×2 and ×0.5: exact in binary, so the values stay 1 and 2
  const double best = best_of_ten([&](int r) {
    const float s = r % 2 ? 0.5f : 2.0f;
#pragma omp parallel for simd schedule(static)
    for (core::Index i = 0; i < n; ++i) pa[i] *= s;
  });
  if (pa[n / 2] != 1.0f) std::abort();  // keeps the update observable
  return 2.0 * double(n) * sizeof(float) / best * 1e-9;
}

namespace {

/// The aircraft frame's acceleration in the benchmark (lattice units): its uniform force −ρ∞ a is
/// the forced periodic reference's too.
constexpr double kFrameAcceleration = 1e-6;

/// Setup::Frame: the aircraft frame as the coupled simulation runs it (the takeoff scenarios' far
/// field) — every face far field with a 4-cell sponge in front, inflow faces included, the ground a
/// moving plane 0.3 of the way up, and set_frame / set_ground called before every step.
/// Setup::FrameNoSponge: the same without the sponge, which issue 3 makes optional: the far-field
/// faces' and the ground's own work.
/// Setup::PeriodicForced: the periodic box with the frame's uniform force, the bulk step the frame's
/// boundary work is measured against (the force is the frame's, but it acts on every fluid cell).
enum class Setup { Periodic, PeriodicForced, Frame, FrameNoSponge };

const char* setup_name(Setup s) {
  switch (s) {
    case Setup::Periodic:
      return "periodic";
    case Setup::PeriodicForced:
      return "periodic_forced";
    case Setup::Frame:
      return "aircraft_frame";
    case Setup::FrameNoSponge:
      return "frame_no_sponge";
  }
  return "?";
}

bool is_frame(Setup s) { return s == Setup::Frame || s == Setup::FrameNoSponge; }

/// One benchmark case: a solver set up as `setup` says, stepped in timed turns (advance) so that
/// several cases can take turns step by step in one round.
template <class L>
class BenchCase {
 public:
  BenchCase(int size, Setup setup) : setup_(setup), size_(size), solver_(config(size, setup)) {
    if (setup == Setup::PeriodicForced)
      solver_.set_uniform_force({-kFrameAcceleration, 0, 0});  // −ρ∞ a, ρ∞ = 1
    if (frame()) solver_.set_ground(z0(), {-0.05, 0, 0});
    solver_.initialize_uniform(1.0, {0.05, 0.02, 0.01});
    advance(2);  // first touch, warm caches
    solver_.reset_profile();
    stepping_ = setters_ = 0, steps_ = 0;
  }

  /// n steps, each after set_frame + set_ground in a frame setup, timed.
  void advance(long n) {
    const auto t0 = Clock::now();
    for (long k = 0; k < n; ++k) {
      if (frame()) {
        const auto ts = Clock::now();
        const long t = solver_.step_count();
        const double u = -0.05 - kFrameAcceleration * double(t);  // slowly accelerating
        solver_.set_frame({u, 0, 0}, {kFrameAcceleration, 0, 0});
        solver_.set_ground(z0() - 1e-4 * double(t), {u, 0, 0});  // slowly climbing
        setters_ += std::chrono::duration<double>(Clock::now() - ts).count();
      }
      solver_.step();
    }
    stepping_ += std::chrono::duration<double>(Clock::now() - t0).count();
    steps_ += n;
  }
  double seconds() const { return stepping_; }
  long steps() const { return steps_; }

  BenchRow row(int threads, double bandwidth) const {
    solver_.check_health();
    BenchRow r;
    r.lattice = L::name;
    r.setup = setup_name(setup_);
    r.cells = long(solver_.grid().n_cells);
    r.threads = threads;
    r.steps = steps_;
    r.mlups = double(r.cells) * double(steps_) / stepping_ * 1e-6;
    r.bytes_per_cell = double(L::Q) * 2.0 * sizeof(float) + double(sizeof(lbm::Flag));
    r.bandwidth_gb_s = bandwidth;
    r.fraction_of_limit = r.mlups * 1e6 / (bandwidth * 1e9 / r.bytes_per_cell);
    r.special_fraction = double(solver_.special_cell_count()) / double(r.cells);
    if (frame()) {
      long solid = 0;
      for (int k = 0; k < size_; ++k)
        for (int j = 0; j < size_; ++j)
          for (int i = 0; i < size_; ++i) solid += solver_.is_solid(i, j, k);
      r.fluid_fraction = 1.0 - double(solid) / double(r.cells);
      const lbm::StepProfile& p = solver_.profile();
      r.face_prepass = p.face_prepass / p.bulk, r.link_prepass = p.link_prepass / p.bulk;
      r.special = p.special / p.bulk, r.setters = setters_ / p.bulk;
    }
    return r;
  }

 private:
  bool frame() const { return is_frame(setup_); }
  double z0() const { return 0.3 * size_ + 0.25; }
  static lbm::SolverConfig config(int size, Setup setup) {
    lbm::SolverConfig cfg;
    cfg.extent = {size, size, size};
    cfg.tau = 0.6;
    cfg.collision = lbm::CollisionKind::Trt;
    cfg.watchdog_every = 0;
    if (is_frame(setup)) {
      cfg.faces.fill(lbm::FaceKind::FarField);
      cfg.u_inf = {-0.05, 0.0, 0.0};
      if (setup == Setup::Frame) {
        cfg.sponge_cells = 4;
        cfg.sponge_inflow = true;
      }
    }
    return cfg;
  }

  Setup setup_;
  int size_;
  lbm::Solver<L> solver_;
  double stepping_ = 0, setters_ = 0;
  long steps_ = 0;
};

/// One case alone, for at least min_seconds and 4 steps.
template <class L>
BenchRow bench_one(int size, int threads, double bandwidth, double min_seconds, Setup setup) {
  omp_set_num_threads(threads);
  BenchCase<L> c(size, setup);
  while (c.seconds() < min_seconds || c.steps() < 4) c.advance(2);
  return c.row(threads, bandwidth);
}

/// One frame round: the forced periodic box and the two frames alive together and stepped in turn,
/// two steps each per turn (both parities alike), the first of them rotating from turn to turn, until
/// each has run min_seconds and 4 steps. The host's drift from second to second then hits the three
/// alike: timed one after the other, for a second each, single rounds strayed by tens of per cent
/// (2026-12-21: the sponge's own cost −15 … +42 % in five rounds of one process).
/// The three are built in an order that turns with the round: where a case's arrays land in physical
/// memory moved its step time by several per cent on the Zen 5 host of 2026-12-23 (the same binary
/// gave the frame without its sponge +3 … +23 % from one process to the next while the rounds within
/// one process agreed; its huge pages were whole in every case), and the allocator hands the freed
/// arrays of one round to the first allocations of the next.
std::vector<BenchRow> frame_round(int size, int threads, double bandwidth, double min_seconds, int round) {
  omp_set_num_threads(threads);
  const Setup setups[3] = {Setup::PeriodicForced, Setup::Frame, Setup::FrameNoSponge};
  std::vector<std::unique_ptr<BenchCase<lbm::D3Q19>>> cases(3);
  for (int m = 0; m < 3; ++m) {
    const int c = (m + round) % 3;
    cases[c] = std::make_unique<BenchCase<lbm::D3Q19>>(size, setups[c]);
  }
  const auto done = [&] {
    for (const auto& c : cases)
      if (c->seconds() < min_seconds || c->steps() < 4) return false;
    return true;
  };
  for (std::size_t turn = 0; !done(); ++turn)
    for (std::size_t k = 0; k < cases.size(); ++k) cases[(turn + k) % cases.size()]->advance(2);
  std::vector<BenchRow> rows;
  for (const auto& c : cases) rows.push_back(c->row(threads, bandwidth));
  return rows;
}

}  // namespace

std::vector<BenchRow> run_bench(const BenchOptions& o) {
  std::map<int, double> bandwidth, update;
  for (int t : o.threads) {
    bandwidth[t] = measure_copy_bandwidth_gb_s(t);
    update[t] = measure_update_bandwidth_gb_s(t);
    core::log_info("bench: copy bandwidth with {} thread(s): {:.1f} GB/s, in-place update {:.1f} GB/s", t,
                   bandwidth[t], update[t]);
  }
  std::vector<BenchRow> rows;
  for (const auto& lattice : o.lattices)
    for (int size : o.sizes)
      for (int t : o.threads) {
        const BenchRow r = lattice == "D3Q27"
                               ? bench_one<lbm::D3Q27>(size, t, bandwidth[t], o.min_seconds, Setup::Periodic)
                               : bench_one<lbm::D3Q19>(size, t, bandwidth[t], o.min_seconds, Setup::Periodic);
        core::log_info("bench: {} {}^3 {} thread(s): {:.1f} MLUPS", r.lattice, size, t, r.mlups);
        rows.push_back(r);
      }
  // Cost of the aircraft frame (far-field faces, with and without their sponge, moving ground,
  // per-step frame updates) against the periodic box with the same uniform force: D3Q19 at 128^3 (or
  // the nearest size asked for) on the most threads, options.frame_rounds rounds, the three stepped
  // in turn within each (frame_round).
  if (o.frame_overhead && !o.sizes.empty()) {
    int size = o.sizes.front();
    for (int n : o.sizes)
      if (std::abs(n - 128) < std::abs(size - 128)) size = n;
    const int t = *std::max_element(o.threads.begin(), o.threads.end());
    for (int pair = 0; pair < o.frame_rounds; ++pair)
      for (BenchRow& r : frame_round(size, t, bandwidth[t], o.min_seconds, pair)) {
        r.pair = pair + 1;
        core::log_info("bench: frame round {}: D3Q19 {}^3 {} {:.1f} MLUPS", pair + 1, size, r.setup, r.mlups);
        rows.push_back(r);
      }
  }
  // The shared machine's bandwidth drifts (46–85 GB/s on 2 threads seen on one day): measure it again
  // after the LBM runs and keep the higher figure, so the fraction of the limit is never flattered.
  for (int t : o.threads) {
    const double again = measure_copy_bandwidth_gb_s(t), update_again = measure_update_bandwidth_gb_s(t);
    core::log_info(
        "bench: copy bandwidth with {} thread(s) after the runs: {:.1f} GB/s, in-place update {:.1f} GB/s", t,
        again, update_again);
    bandwidth[t] = std::max(bandwidth[t], again);
    update[t] = std::max(update[t], update_again);
  }
  for (auto& r : rows) {
    r.bandwidth_gb_s = bandwidth[r.threads];
    r.fraction_of_limit = r.mlups * 1e6 / (r.bandwidth_gb_s * 1e9 / r.bytes_per_cell);
    r.update_bandwidth_gb_s = update[r.threads];
    r.fraction_of_update_limit = r.mlups * 1e6 / (r.update_bandwidth_gb_s * 1e9 / r.bytes_per_cell);
  }
  return rows;
}

RoundSpread round_spread(std::vector<double> v) {
  RoundSpread r;
  r.rounds = int(v.size());
  if (v.empty()) return r;
  std::sort(v.begin(), v.end());
  const std::size_t h = v.size() / 2;
  r.median = v.size() % 2 ? v[h] : 0.5 * (v[h - 1] + v[h]);
  r.low = v.front(), r.high = v.back();
  return r;
}

std::string format_bench(const std::vector<BenchRow>& rows, bool as_json) {
  if (as_json) {
    nlohmann::json j;
    j["rows"] = nlohmann::json::array();
    for (const auto& r : rows)
      j["rows"].push_back({{"lattice", r.lattice},
                           {"setup", r.setup},
                           {"pair", r.pair},
                           {"cells", r.cells},
                           {"threads", r.threads},
                           {"mlups", r.mlups},
                           {"bytes_per_cell", r.bytes_per_cell},
                           {"bandwidth_gb_s", r.bandwidth_gb_s},
                           {"fraction_of_limit", r.fraction_of_limit},
                           {"update_bandwidth_gb_s", r.update_bandwidth_gb_s},
                           {"fraction_of_update_limit", r.fraction_of_update_limit},
                           {"steps", r.steps},
                           {"special_fraction", r.special_fraction},
                           {"fluid_fraction", r.fluid_fraction},
                           {"boundary_fraction", r.boundary_fraction()},
                           {"face_prepass_fraction", r.face_prepass},
                           {"link_prepass_fraction", r.link_prepass},
                           {"special_list_fraction", r.special},
                           {"setters_fraction", r.setters}});
    return j.dump(2) + "\n";
  }
  std::string s =
      "lattice   setup           cells       threads  MLUPS    B/cell  copy GB/s  limit MLUPS  fraction  "
      "update GB/s  fraction (update)  special\n";
  for (const auto& r : rows)
    s += core::fmt(
        "{:<9} {:<15} {:<11} {:<8} {:<8.1f} {:<7.0f} {:<10.1f} {:<12.1f} {:<9.2f} {:<12.1f} {:<18.2f} "
        "{:.3f}\n",
        r.lattice, r.setup, r.cells, r.threads, r.mlups, r.bytes_per_cell, r.bandwidth_gb_s,
        r.bandwidth_gb_s * 1e3 / r.bytes_per_cell, r.fraction_of_limit, r.update_bandwidth_gb_s,
        r.fraction_of_update_limit, r.special_fraction);
  // the frame's cost, for each frame setup, per round: (frame time / forced periodic time) − 1 per
  // step; the same against the forced periodic step scaled to the frame's non-solid cells (the bulk
  // work the frame does, its ground's solid rows skipped: issue 3's measure); and the boundary parts'
  // own time against the frame's bulk pass (their means)
  struct FrameCost {
    std::vector<double> ratio, over_fluid;
    double fluid = 1, parts[4] = {0, 0, 0, 0};
  };
  // the sponge's own cost: per round, the frame with it against the frame without it
  std::vector<double> sponge_ratio;
  std::map<std::string, FrameCost> cost;
  for (std::size_t a = 0; a < rows.size(); ++a) {
    if (rows[a].pair == 0 || rows[a].setup != "periodic_forced") continue;
    const BenchRow *with = nullptr, *without = nullptr;
    for (std::size_t b = a + 1; b < rows.size() && rows[b].pair == rows[a].pair; ++b) {
      const BenchRow& fr = rows[b];
      if (fr.setup == "aircraft_frame") with = &fr;
      if (fr.setup == "frame_no_sponge") without = &fr;
      FrameCost& c = cost[fr.setup];
      c.ratio.push_back(rows[a].mlups / fr.mlups - 1.0);
      c.over_fluid.push_back(rows[a].mlups / fr.mlups / fr.fluid_fraction - 1.0);
      c.fluid = fr.fluid_fraction;
      c.parts[0] += fr.face_prepass, c.parts[1] += fr.link_prepass, c.parts[2] += fr.special,
          c.parts[3] += fr.setters;
    }
    if (with && without) sponge_ratio.push_back(without->mlups / with->mlups - 1.0);
  }
  // "+x % (median of n rounds, lo … hi)" of the relative changes v
  const auto summary = [](std::vector<double> v) {
    const RoundSpread m = round_spread(std::move(v));
    return core::fmt("{:+.1f} % (median of {} round{}, {:+.1f} … {:+.1f})", 100 * m.median, m.rounds,
                     m.rounds == 1 ? "" : "s", 100 * m.low, 100 * m.high);
  };
  for (const auto& [setup, c] : cost) {
    const char* what = setup == "aircraft_frame" ? "far field with sponge + moving ground"
                                                 : "far field without sponge + moving ground";
    const double n = double(c.ratio.size());
    double parts[4], total = 0;  // total: BenchRow::boundary_fraction's sum, of the means
    for (int p = 0; p < 4; ++p) parts[p] = c.parts[p] * 100.0 / n, total += parts[p];
    s += core::fmt(
        "{} ({}): step time {} against the periodic step with the same uniform force (the bulk loop "
        "skips its ground's solid rows)\n",
        setup, what, summary(c.ratio));
    s += core::fmt(
        "{}: boundary work (ground and far field) {} against the forced periodic step scaled to its "
        "{:.1f} % non-solid cells (all the frame does beyond their bulk update)\n",
        setup, summary(c.over_fluid), c.fluid * 100.0);
    s += core::fmt(
        "{}: boundary parts take {:.1f} % of its bulk pass (face pre-pass {:.1f}, wall links {:.1f}, "
        "special list {:.1f}, set_frame + set_ground {:.1f}; not counted, as they run inside the bulk "
        "pass: the open x-end cells, the x faces' state off their edges and the sponge)\n",
        setup, total, parts[0], parts[1], parts[2], parts[3]);
  }
  if (!sponge_ratio.empty())
    s += core::fmt("the sponge alone: aircraft_frame's step {} against frame_no_sponge's\n",
                   summary(sponge_ratio));
  return s;
}

}  // namespace gyro::scenarios
