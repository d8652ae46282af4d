// fsq_bench_reference: float128 reference values for the work-precision study (bench/) at the
// depths the study asks for, d/h in {0, 0.5, 1, 2, 2.99}, Gaussian kernel h = 1, b = 3, point
// x0 = 0.3 h, the "quadratic" field set of tools/reference/SPEC.md.
//
// tools/reference/fsq_flat_reference only computes its own 13 depth ratios d/delta; these
// depths are not among them, hence this small generator. Like that one it shares no code with
// lib/ (no fsq header): own kernel, own fields (those of float128_common.hpp, shared with the
// other generators), float128 (113-bit) nested Boost tanh_sinh over Cartesian strips
// (outer eta = y* - y0, inner xi = x* - x0). It differs in how Gamma(x*) is
// found: for the Gaussian the inner (xi) integral of W along a chord has a closed form,
//   int_{-a}^{a} W dxi = C [h sqrt(pi) exp(-eta^2/h^2) erf(a/h) - 2 a exp(-b^2)],  a^2 = delta^2 -
//   eta^2,
// so Gamma(D) = 1 - int_D^delta (that) d eta is a 1-D tanh-sinh integral of erf. With --depths
// the caller may add the d/h = 0.3, 0.75, 1.5, 2.97 of fsq_flat_reference's d/delta = 0.1, 0.25,
// 0.5, 0.99 to compare both generators (tools/reference/BENCH.md gives the agreement).
//
// Output: the CSV of tools/reference/SPEC.md (kernel,h,b,fields,x,y,d_over_delta,quantity,
// component,value,error) on stdout, 20 significant digits; error = outer tanh-sinh estimate +
// interval length x the largest inner estimate (+ 4 x L1 x Gamma(x*) error for the C forms).
//
// Quantities (SPEC.md definitions): Gamma, gradGamma, gradp_B, gradp_C, divu_full, divu_C.
#include <omp.h>

#include <algorithm>
#include <array>
#include <boost/math/special_functions/erf.hpp>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "float128_common.hpp"

namespace {

using namespace fsq_reference;

struct Options {
  std::vector<std::string> depths{"0", "0.5", "1", "2", "2.99"};  // d/h, as text (exact in the CSV)
  R tol_outer = R("1e-22"), tol_inner = R("1e-24"), tol_gamma = R("1e-26");
  int threads = 2;
};
Options g_opt;

/// The Gaussian's int_{-a}^{a} W(sqrt(xi^2 + eta^2)) dxi for a^2 = delta^2 - eta^2 (closed form,
/// see the header).
R chord(const Kernel& K, const R& eta, const R& a) {
  return K.C *
         (K.h * sqrt(kPi) * exp(-eta * eta / K.h2) * boost::math::erf(a / K.h) - 2 * a * K.eb2);
}

/// The field set of this file: the "quadratic" one of SPEC.md.
constexpr FType kFields = FType::Quadratic;

struct Quads {
  tanh_sinh<R> outer{12, R("1e-40")}, inner{12, R("1e-40")}, gamma{12, R("1e-40")};
};
Quads& quads() {
  static thread_local Quads q;
  return q;
}

/// Gamma at depth D >= 0 of the flat surface: 1 - int_D^delta chord(eta) d eta (1 for D >= delta).
Res gamma_at_depth(const Kernel& K, const R& D) {
  if (D >= K.delta) return {R(1), R(0), R(1)};
  const R lo = D, hi = K.delta;
  auto f = [&](R eta, R c) -> R {
    const R a2 = gap2(eta, c, lo, hi, K.delta);
    return a2 > 0 ? chord(K, eta, sqrt(a2)) : R(0);
  };
  Res r = ts_integrate(quads().gamma, f, lo, hi, g_opt.tol_gamma);
  r.val = 1 - r.val;
  return r;
}

struct Point {
  std::string d_over_h;
  R x0, y0, d;
};

/// int_{Omega*} f(xi, eta, s, gstar) over strips eta in [-delta, min(d, delta)], split at the
/// given eta; gstar = Gamma(x*) (constant along a strip for the flat surface) when with_gamma.
template <class F>
Res strips(const Kernel& K, const Point& P, F&& f, bool with_gamma, R* gamma_err) {
  std::vector<R> ends{-K.delta};
  const R top = std::min(P.d, K.delta);
  // Gamma(x*) = 1 below y* = -delta (eta = d - delta): not smooth across that line
  if (with_gamma && P.d - K.delta > -K.delta && P.d - K.delta < top) ends.push_back(P.d - K.delta);
  ends.push_back(top);
  Res total;
  for (std::size_t k = 0; k + 1 < ends.size(); ++k) {
    const R a_o = ends[k], b_o = ends[k + 1];
    R inner_err = 0;
    auto outer = [&](R eta, R c) -> R {
      const R X2 = gap2(eta, c, a_o, b_o, K.delta);
      if (!(X2 > 0)) return R(0);
      const R X = sqrt(X2);
      R gstar = 1;
      if (with_gamma) {
        const Res g = gamma_at_depth(K, P.d - eta);
        gstar = g.val;
        *gamma_err = std::max(*gamma_err, g.err);
      }
      auto in = [&](R xi, R ci) -> R { return f(xi, eta, gap2(xi, ci, -X, X, X), gstar); };
      const Res r = ts_integrate(quads().inner, in, -X, X, g_opt.tol_inner);
      inner_err = std::max(inner_err, r.err);
      return r.val;
    };
    const Res r = ts_integrate(quads().outer, outer, a_o, b_o, g_opt.tol_outer);
    total.val += r.val;
    total.err += r.err + (b_o - a_o) * inner_err;
    total.l1 += r.l1;
  }
  return total;
}

/// The free-surface piece eta = d, xi in [-a, a]: int f(xi, s) dxi (zero when d >= delta).
template <class F>
Res surface(const Kernel& K, const Point& P, F&& f) {
  if (!(P.d < K.delta)) return {};
  const R a = sqrt((K.delta - P.d) * (K.delta + P.d));
  auto g = [&](R xi, R c) -> R { return f(xi, gap2(xi, c, -a, a, a)); };
  return ts_integrate(quads().inner, g, -a, a, g_opt.tol_inner);
}

struct Row {
  std::string fields, quantity, component;
  R value, error;
};

/// One quantity component at one point (the unit of parallel work).
struct Task {
  int point;
  std::string quantity, component;
};

Row compute(const Kernel& K, const Point& P, const Task& t, const R& gamma_x,
            const R& gamma_x_err) {
  const int c = t.component == "y" ? 1 : 0;
  const R p0 = field_p(kFields, P.x0, P.y0);
  R u0, v0;
  field_u(kFields, P.x0, P.y0, u0, v0);
  // grad W = G (x - x*) = G (-xi, -eta)
  auto gradW = [&](const R& xi, const R& eta, const R& s) {
    const R g = K.G(xi * xi + eta * eta, s);
    return std::array<R, 2>{-g * xi, -g * eta};
  };
  R gerr = 0;
  Res r;
  const std::string& q = t.quantity;
  if (q == "Gamma") {
    r = strips(
        K, P, [&](R xi, R eta, R s, R) { return K.W(xi * xi + eta * eta, s); }, false, &gerr);
  } else if (q == "gradGamma") {
    r = strips(
        K, P, [&](R xi, R eta, R s, R) { return gradW(xi, eta, s)[c]; }, false, &gerr);
  } else if (q == "gradp_B") {
    r = strips(
        K, P,
        [&](R xi, R eta, R s, R) {
          return (field_p(kFields, P.x0 + xi, P.y0 + eta) + p0) * gradW(xi, eta, s)[c];
        },
        false, &gerr);
  } else if (q == "gradp_C") {
    r = strips(
        K, P,
        [&](R xi, R eta, R s, R gs) {
          return (field_p(kFields, P.x0 + xi, P.y0 + eta) / gamma_x + p0 / gs) *
                 gradW(xi, eta, s)[c];
        },
        true, &gerr);
    // first order in the error of Gamma(x): |int p* gradW| / Gamma^2 <= L1 / Gamma
    r.err += 4 * r.l1 * (gerr + gamma_x_err / gamma_x);
  } else if (q == "divu_full" || q == "divu_C") {
    const bool cform = q == "divu_C";
    r = strips(
        K, P,
        [&](R xi, R eta, R s, R gs) {
          const auto g = gradW(xi, eta, s);
          R u, v;
          field_u(kFields, P.x0 + xi, P.y0 + eta, u, v);
          return ((u - u0) * g[0] + (v - v0) * g[1]) / gs;
        },
        cform, &gerr);
    if (cform) {
      r.err += 4 * r.l1 * gerr;
    } else {  // + int_fs (u* - u).n* W dS*, n* = (0, 1) on y* = 0
      const Res s = surface(K, P, [&](R xi, R s2) {
        R u, v;
        field_u(kFields, P.x0 + xi, R(0), u, v);
        return (v - v0) * K.W(xi * xi + P.d * P.d, s2);
      });
      r.val += s.val;
      r.err += s.err;
    }
  }
  const bool field = q != "Gamma" && q != "gradGamma";
  return {field ? field_name(kFields) : "none", q, t.component, r.val, r.err};
}

std::vector<std::string> split_list(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ','))
    if (!item.empty()) out.push_back(item);
  return out;
}

// The study's points x = (0.3 h, -d) at the depths of --depths, as the doubles fsq receives.
std::vector<Point> study_points(double h) {
  std::vector<Point> pts;
  for (const auto& s : g_opt.depths) {
    Point P;
    P.d_over_h = s;
    P.d = R(std::strtod(s.c_str(), nullptr) * h);  // the point as the double fsq receives
    P.x0 = R(0.3 * h);
    P.y0 = P.d > 0 ? R(-P.d) : R(0);  // no "-0" in the CSV
    pts.push_back(P);
  }
  return pts;
}

// Gamma(D) at the working tolerance against a tighter one at 9 depths: the largest difference.
R gamma_calibration(const Kernel& K) {
  R gamma_cal = 0;
  for (const char* f : {"0", "0.01", "0.5", "1", "2", "2.5", "2.9", "2.99", "2.999999"}) {
    const R D = R(f);
    const R a = gamma_at_depth(K, D).val;
    const R saved = g_opt.tol_gamma;
    g_opt.tol_gamma = R("1e-30");
    const R tight = gamma_at_depth(K, D).val;
    g_opt.tol_gamma = saved;
    gamma_cal = std::max(gamma_cal, R(abs(a - tight)));
  }
  return gamma_cal;
}

void write_csv(const std::string& command, const Kernel& K, const std::vector<Point>& pts,
               const std::vector<Task>& tasks, const std::vector<Row>& rows, const R& gamma_cal,
               double secs) {
  R worst = 0;
  for (const Row& r : rows) worst = std::max(worst, r.error);
  std::printf(
      "# what: float128 reference for the work-precision study, kernel gaussian h=1 b=3, x0 = 0.3 "
      "h, quadratic fields\n");
  std::printf(
      "# how: Cartesian strips (outer eta = y*-y0, inner xi = x*-x0), nested Boost tanh_sinh in "
      "boost::multiprecision::float128, "
      "split at the support ends, eta = d, and (C forms) at -y* = delta; Gamma(x*) = 1 - "
      "int_D^delta of the closed-form chord "
      "integral (erf), 1-D tanh_sinh; tolerances outer %s inner %s Gamma(x*) %s; independent of "
      "lib/ (tools/reference/BENCH.md); "
      "run time %.0f s on %d threads\n",
      fmt(g_opt.tol_outer, "%.0Qe").c_str(), fmt(g_opt.tol_inner, "%.0Qe").c_str(),
      fmt(g_opt.tol_gamma, "%.0Qe").c_str(), secs, g_opt.threads);
  std::printf("# command: %s > reference_data/bench_gaussian_h1_b3.csv\n", command.c_str());
  std::printf(
      "# precision: largest error estimate over the file %s (absolute); Gamma(D) at 1e-26 vs 1e-30 "
      "differs by at most %s at 9 depths\n",
      fmt(worst, "%.2Qe").c_str(), fmt(gamma_cal, "%.2Qe").c_str());
  std::printf("kernel,h,b,fields,x,y,d_over_delta,quantity,component,value,error\n");
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const Point& P = pts[tasks[k].point];
    const Row& r = rows[k];
    std::printf("gaussian,1,3,%s,%s,%s,%s,%s,%s,%s,%s\n", r.fields.c_str(),
                fmt(P.x0, "%.19Qg").c_str(), fmt(P.y0, "%.20Qg").c_str(),
                fmt(P.d / K.delta, "%.19Qg").c_str(), r.quantity.c_str(), r.component.c_str(),
                csv_value(r.value).c_str(), csv_error(r.error).c_str());
  }
}

int run(const std::string& command) {
  const double t0 = now_s();
  const double h = 1.0, b = 3.0;
  const Kernel K = Kernel::gaussian(h, b);
  const std::vector<Point> pts = study_points(h);
  // Gamma(x) at each point, needed inside gradp_C (its error enters that row's estimate)
  std::vector<Res> gamma_x(pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i) {
    R unused = 0;
    gamma_x[i] = strips(
        K, pts[i], [&](R xi, R eta, R s, R) { return K.W(xi * xi + eta * eta, s); }, false,
        &unused);
  }
  std::vector<Task> tasks;
  const std::vector<std::pair<std::string, std::vector<std::string>>> quantities = {
      {"Gamma", {"0"}},        {"gradGamma", {"x", "y"}}, {"gradp_B", {"x", "y"}},
      {"gradp_C", {"x", "y"}}, {"divu_full", {"0"}},      {"divu_C", {"0"}}};
  for (int i = 0; i < static_cast<int>(pts.size()); ++i)
    for (const auto& [q, comps] : quantities)
      for (const auto& c : comps) tasks.push_back({i, q, c});
  std::vector<Row> rows(tasks.size());
#pragma omp parallel for schedule(dynamic, 1) num_threads(g_opt.threads)
  for (std::size_t k = 0; k < tasks.size(); ++k) {
    const Task& t = tasks[k];
    rows[k] = compute(K, pts[t.point], t, gamma_x[t.point].val, gamma_x[t.point].err);
    std::fprintf(stderr, "  d/h %s %s.%s done\n", pts[t.point].d_over_h.c_str(), t.quantity.c_str(),
                 t.component.c_str());
  }
  // calibration of Gamma(D): the same at a tighter tolerance (the estimate used is the larger)
  const R gamma_cal = gamma_calibration(K);
  write_csv(command, K, pts, tasks, rows, gamma_cal, now_s() - t0);
  return 0;
}

void usage() {
  std::fprintf(
      stderr,
      "usage: fsq_bench_reference [--depths 0,0.5,1,2,2.99] [--threads N] [--tol-outer X]\n"
      "                           [--tol-inner X] [--tol-gamma X] > "
      "reference_data/bench_gaussian_h1_b3.csv\n"
      "  depths are d/h (Gaussian h = 1, b = 3, x0 = 0.3 h, quadratic fields)\n");
}

}  // namespace

int main(int argc, char** argv) {
  std::string command = "build/release/tools/reference/fsq_bench_reference";
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "-h" || a == "--help") {
      usage();
      return 0;
    }
    if (i + 1 >= argc) {
      usage();
      return 2;
    }
    const std::string v = argv[++i];
    command.append(" ").append(a).append(" ").append(v);
    if (a == "--depths")
      g_opt.depths = split_list(v);
    else if (a == "--threads")
      g_opt.threads = std::max(1, std::atoi(v.c_str()));
    else if (a == "--tol-outer")
      g_opt.tol_outer = R(v);
    else if (a == "--tol-inner")
      g_opt.tol_inner = R(v);
    else if (a == "--tol-gamma")
      g_opt.tol_gamma = R(v);
    else {
      usage();
      return 2;
    }
  }
  return run(command);
}
