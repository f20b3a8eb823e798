#include "omnitopo/harness/supervisor.h"

#include <cmath>
#include <cstdio>

namespace omnitopo::harness {

Status WatchdogConfig::validate() const {
  if (!(odometry_timeout_s > 0.0 && std::isfinite(odometry_timeout_s)))
    return Error{"must be a positive number of seconds", "odometry_timeout_s"};
  if (!(cloud_timeout_s > 0.0 && std::isfinite(cloud_timeout_s)))
    return Error{"must be a positive number of seconds", "cloud_timeout_s"};
  return Ok{};
}

const char* modeName(Mode m) {
  switch (m) {
    case Mode::Idle: return "idle";
    case Mode::Exploring: return "exploring";
    case Mode::Paused: return "paused";
    case Mode::Holding: return "holding";
    case Mode::Finished: return "finished";
    case Mode::Stopped: return "stopped";
  }
  return "?";
}

const char* faultName(Fault f) {
  switch (f) {
    case Fault::StaleOdometry: return "stale odometry";
    case Fault::StaleCloud: return "stale clouds";
    case Fault::BadOdometry: return "bad odometry";
    case Fault::UnexpectedFrame: return "cloud in an unexpected frame";
    case Fault::TimeJumpedBack: return "time jumped back";
    case Fault::PlannerFailed: return "planner failed";
  }
  return "?";
}

Supervisor::Supervisor(const WatchdogConfig& cfg) : cfg_(cfg) { OMNITOPO_EXPECTS("HARN-3", cfg.validate().ok()); }

void Supervisor::odometry(double now, const Vec3& p_W) {
  OMNITOPO_EXPECTS("HARN-3", p_W.allFinite());
  odom_p_W_ = p_W;
  last_odom_ = now;
}

void Supervisor::cloud(double now) { last_cloud_ = now; }

void Supervisor::command(const planner::Trajectory& trajectory, bool replanned, bool finished) {
  if (mode_ != Mode::Exploring) return;
  if (replanned || !trajectory_) {
    trajectory_ = trajectory;
    ++trajectory_id_;
  }
  if (finished) {
    hold_p_W_ = trajectory_->endPosition();
    mode_ = Mode::Finished;
  }
}

Vec3 Supervisor::currentSetpointPosition(double now) const {
  if (mode_ == Mode::Exploring && trajectory_) return trajectory_->position(plannerTime(now));
  return odom_p_W_.value_or(hold_p_W_);
}

void Supervisor::hold(Mode m, double now) {
  // Faults hold where the vehicle was last measured; a pause holds on the trajectory it was flying.
  hold_p_W_ = m == Mode::Paused ? currentSetpointPosition(now) : odom_p_W_.value_or(currentSetpointPosition(now));
  mode_ = m;
}

void Supervisor::fault(Fault f, const std::string& why, double now) {
  if (mode_ == Mode::Holding || mode_ == Mode::Stopped || mode_ == Mode::Finished) return;
  hold(Mode::Holding, now);
  fault_ = f;
  char where[96];
  std::snprintf(where, sizeof where, "; holding at (%.2f, %.2f, %.2f)", hold_p_W_.x(), hold_p_W_.y(), hold_p_W_.z());
  alarm_ = std::string(faultName(f)) + ": " + why + where;
}

Status Supervisor::start(double now) {
  if (mode_ == Mode::Idle) {
    if (!odom_p_W_) return Error{"no odometry received yet", "start"};
    mode_ = Mode::Exploring;
    last_cloud_ = now;
    return Ok{};
  }
  if (mode_ == Mode::Paused) {
    paused_total_ += now - paused_since_;
    mode_ = Mode::Exploring;
    last_cloud_ = now;
    return Ok{};
  }
  if (mode_ == Mode::Exploring) return Ok{};
  return Error{std::string("cannot start from ") + modeName(mode_) +
                   (fault_ ? std::string(" after ") + faultName(*fault_) + ": restart the node" : std::string()),
               "start"};
}

Status Supervisor::pause(double now) {
  if (mode_ != Mode::Exploring) return Error{std::string("cannot pause from ") + modeName(mode_), "pause"};
  hold(Mode::Paused, now);
  paused_since_ = now;
  return Ok{};
}

void Supervisor::stop(double now) {
  if (mode_ == Mode::Stopped) return;
  if (mode_ == Mode::Exploring || mode_ == Mode::Idle) hold(Mode::Stopped, now);
  mode_ = Mode::Stopped;
}

std::optional<Setpoint> Supervisor::tick(double now) {
  char why[128];
  if (now < last_tick_) {
    std::snprintf(why, sizeof why, "the node clock went back by %.3f s", last_tick_ - now);
    fault(Fault::TimeJumpedBack, why, now);
  }
  last_tick_ = std::max(last_tick_, now);
  if (mode_ == Mode::Exploring && now - last_odom_ > cfg_.odometry_timeout_s) {
    std::snprintf(why, sizeof why, "last odometry %.3f s ago (odometry_timeout %.3f s)", now - last_odom_,
                  cfg_.odometry_timeout_s);
    fault(Fault::StaleOdometry, why, now);
  }
  if (mode_ == Mode::Exploring && now - last_cloud_ > cfg_.cloud_timeout_s) {
    std::snprintf(why, sizeof why, "last usable cloud %.3f s ago (cloud_timeout %.3f s)", now - last_cloud_,
                  cfg_.cloud_timeout_s);
    fault(Fault::StaleCloud, why, now);
  }
  if (!odom_p_W_ && mode_ == Mode::Idle) return std::nullopt;
  Setpoint sp;
  sp.t_s = now;
  if (mode_ == Mode::Exploring && trajectory_) {
    const double t = plannerTime(now);
    sp.p_W = trajectory_->position(t);
    sp.v_W = trajectory_->velocity(t);
    sp.a_W = trajectory_->acceleration(t);
    sp.trajectory_id = trajectory_id_;
    return sp;
  }
  // Idle, or exploring before the first trajectory: where the vehicle is; every other mode: the fixed hold.
  sp.p_W = (mode_ == Mode::Idle || mode_ == Mode::Exploring) ? *odom_p_W_ : hold_p_W_;
  sp.hover = true;
  OMNITOPO_ENSURES("HARN-3", sp.v_W.isZero() && sp.a_W.isZero() && sp.p_W.allFinite());
  return sp;
}

std::optional<std::string> Supervisor::takeAlarm() {
  std::optional<std::string> a = std::move(alarm_);
  alarm_.reset();
  return a;
}

}  // namespace omnitopo::harness
