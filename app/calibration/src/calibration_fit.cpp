// Fitting the free physics parameters to the FIRASim traces: Levenberg-Marquardt over all traces
// at once, with a forward-difference Jacobian (each column one replay of every trace).
#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

#include "vsss/app/calibration.h"
#include "vsss/sim/physics_profiles.h"

namespace vsss::app {
namespace {

// Every residual is an error over its allowance: a trace's position errors per frame over the
// RMS limit (divided by sqrt(n), so that the trace's part is (RMS / limit)^2) and each figure's
// error over its tolerance.
Eigen::VectorXd residuals(const std::vector<Trace>& traces, const sim::SimConfig& c) {
  std::vector<double> r;
  for (const Trace& tr : traces) {
    const auto ours = replayTrace(tr, c);
    const bool robot = tr.setup.kind.rfind("robot", 0) == 0;
    const double scale = 1.0 / std::sqrt(static_cast<double>(ours.size()));
    for (std::size_t k = 0; k < ours.size(); ++k) {
      const sim::Vec2 db = ours[k].ball - tr.frames[k].ball;
      r.push_back(db.x / 0.02 * scale);
      r.push_back(db.y / 0.02 * scale);
      if (robot) {
        const sim::Vec2 dr = ours[k].robot.position - tr.frames[k].robot.position;
        r.push_back(dr.x / 0.01 * scale);
        r.push_back(dr.y / 0.01 * scale);
      }
    }
    const auto theirs = traceFigures(tr, tr.frames);
    const auto mine = traceFigures(tr, ours);
    for (std::size_t i = 0; i < theirs.size(); ++i) {
      const double want = theirs[i].value;
      if (!std::isfinite(want) || want == 0.0) continue;
      const double got = i < mine.size() ? mine[i].value : NAN;
      // A figure our trajectory does not have (no bounce, no stop) counts as fully off.
      r.push_back(std::isfinite(got) ? (got - want) / (0.1 * std::abs(want)) : 10.0);
    }
  }
  return Eigen::Map<Eigen::VectorXd>(r.data(), static_cast<Eigen::Index>(r.size()));
}

}  // namespace

std::vector<std::string> defaultFreeParameters() {
  return {"robot.wheel_track",         "robot.caster_friction",  "robot.wheel_inertia",
          "ball.rolling_deceleration", "ball.placement_drop",    "ball.wall_spin_kept_normal",
          "ball.wall_spin_kept_along", "restitution.ball_robot", "restitution.robot_wall"};
}

FitReport fitPhysics(const std::vector<Trace>& traces, const sim::SimConfig& start,
                     const std::vector<std::string>& free_keys, int max_iterations) {
  std::vector<const sim::ConfigField*> fields;
  for (const auto& k : free_keys) {
    const sim::ConfigField* f = sim::findConfigField(k);
    if (!f || f->integer) throw std::invalid_argument("cannot fit '" + k + "': not a real field");
    fields.push_back(f);
  }
  const auto n = static_cast<Eigen::Index>(fields.size());
  const auto apply = [&](const Eigen::VectorXd& x) {
    sim::SimConfig c = start;
    for (Eigen::Index i = 0; i < n; ++i) {
      const auto* f = fields[static_cast<std::size_t>(i)];
      // Stay inside the field's range (just above an open minimum).
      const double lo = f->open_min ? f->min + 1e-9 * std::max(1.0, std::abs(f->min)) : f->min;
      f->set(c, std::clamp(x[i], lo, f->max));
    }
    return c;
  };
  Eigen::VectorXd x(n);
  for (Eigen::Index i = 0; i < n; ++i) x[i] = fields[static_cast<std::size_t>(i)]->get(start);
  x = [&] {  // clamp the start into range
    const sim::SimConfig c = apply(x);
    Eigen::VectorXd y(n);
    for (Eigen::Index i = 0; i < n; ++i) y[i] = fields[static_cast<std::size_t>(i)]->get(c);
    return y;
  }();

  FitReport report;
  Eigen::VectorXd r = residuals(traces, apply(x));
  report.cost_before = r.squaredNorm();
  double lambda = 1e-2;
  for (int it = 0; it < max_iterations; ++it) {
    report.iterations = it + 1;
    Eigen::MatrixXd J(r.size(), n);
    for (Eigen::Index i = 0; i < n; ++i) {
      const double h = 1e-3 * std::max(std::abs(x[i]), 1e-2);
      Eigen::VectorXd xh = x;
      xh[i] += h;
      J.col(i) = (residuals(traces, apply(xh)) - r) / h;
    }
    const Eigen::MatrixXd JtJ = J.transpose() * J;
    const Eigen::VectorXd g = J.transpose() * r;
    bool improved = false;
    for (int tries = 0; tries < 8 && !improved; ++tries) {
      Eigen::MatrixXd A = JtJ;
      A.diagonal() += lambda * JtJ.diagonal().cwiseMax(1e-12);
      const Eigen::VectorXd step = A.ldlt().solve(-g);
      Eigen::VectorXd xn = x + step;
      const sim::SimConfig cn = apply(xn);
      for (Eigen::Index i = 0; i < n; ++i) xn[i] = fields[static_cast<std::size_t>(i)]->get(cn);
      const Eigen::VectorXd rn = residuals(traces, cn);
      if (rn.squaredNorm() < r.squaredNorm()) {
        const bool tiny = r.squaredNorm() - rn.squaredNorm() < 1e-9 * r.squaredNorm();
        x = xn, r = rn, lambda = std::max(lambda / 3, 1e-7), improved = true;
        if (tiny) it = max_iterations;  // converged
      } else {
        lambda *= 4;
      }
    }
    if (!improved) break;
  }
  report.fitted = apply(x);
  report.cost_after = r.squaredNorm();
  return report;
}

}  // namespace vsss::app
