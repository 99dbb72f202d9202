#include "gazelab/tools/hardware_tools.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ostream>
#include <thread>

#include "gazelab/core/error.hpp"
#include "gazelab/core/units.hpp"
#include "gazelab/hw/safe_actuators.hpp"
#include "gazelab/hw/serial_backends.hpp"
#include "gazelab/hw/urdf_limits.hpp"

namespace gazelab {

namespace {

// An emulated board's own account, from the bytes it decoded (not from what the host meant to send): each mapped
// joint's last command, or that none came. Once every byte written has been taken off the line (1 s at most).
void report_board(const SerialConnection& c, const Rig& rig, std::ostream& out) {
  if (!c.board || !c.line) return;
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(1);
  while (c.board->bytes_taken() < c.line->bytes_written() && std::chrono::steady_clock::now() < until)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  out << "the emulated board decoded:";
  for (const auto& j : rig.actuators.joints) {
    out << " " << j.joint << " ";
    const auto d = c.board->decoded_command(j);
    const double v = !d ? 0.0 : j.axis == Axis::zoom ? d->value : rad2deg(d->value);
    const double shown = std::abs(v) < 5e-4 ? 0.0 : v;  // no "-0.000"
    char text[64] = "no command";
    if (d && d->mode == CommandMode::velocity)
      std::snprintf(text, sizeof text, "%.3f deg/s", shown);
    else if (d && j.axis == Axis::zoom)
      std::snprintf(text, sizeof text, "zoom %.4f", shown);
    else if (d)
      std::snprintf(text, sizeof text, "%.3f deg", shown);
    out << text << ";";
  }
  out << "\n";
}

}  // namespace

void probe_rig(const Rig& rig, const std::filesystem::path& urdf, std::ostream& out) {
  SerialConnection c = connect_rig(rig, urdf);
  out << rig.actuators.type << " on " << c.backend->transport().describe() << " at " << rig.actuators.baud
      << " baud: port open\n";
  c.backend->probe(out);
  report_board(c, rig, out);
}

namespace {

// Said (and flushed) as the move starts: the line is open and the joint on its way (what a script waits for).
void moving(std::ostream& out, const JointName& joint, double from, double to) {
  out << joint << ": moving from " << rad2deg(from) << " deg to " << rad2deg(to) << " deg" << std::endl;
}

// A velocity-mode joint (a Dynamixel bus) is steered onto the angle by its encoder: a rate proportional to the error
// (4 /s, at least 2 deg/s so that it never rounds to no motion, at most the URDF's speed), zero once within
// a tenth of a degree (or one encoder tick).
template <class Clock>
bool jog_by_rate(SafeActuators& safe, const JointName& joint, double target, double reachable, double vmax, double tick,
                 double period, const Clock& clock, std::ostream& out, const std::atomic<bool>* interrupt) {
  auto measured = [&] {
    for (const auto& s : safe.read())
      if (s.joint == joint) return s.position;
    throw std::invalid_argument("the backend reads no position for " + joint);
  };
  double q = measured();
  moving(out, joint, q, reachable);
  const double deadline = clock() + std::abs(reachable - q) / vmax + 3.0;
  const double tolerance = std::max(tick, deg2rad(0.1));
  while (std::abs(reachable - q) > tolerance) {
    if ((interrupt && interrupt->load()) || clock() > deadline) {
      safe.stop();
      out << joint << ": stopped at " << rad2deg(q) << " deg ("
          << (clock() > deadline ? "the move overran its time" : "interrupted") << ")\n";
      return false;
    }
    const double e = reachable - q;
    const double rate = std::copysign(std::clamp(4.0 * std::abs(e), deg2rad(2.0), vmax), e);
    safe.write({{joint, CommandMode::velocity, rate}});
    std::this_thread::sleep_for(std::chrono::duration<double>(period));
    q = measured();
  }
  safe.write({{joint, CommandMode::velocity, 0.0}});
  out << joint << ": " << rad2deg(q) << " deg" << (reachable != target ? " (clamped to the URDF's limit)" : "")
      << " after " << clock() << " s (velocity mode, held at zero rate)\n";
  return true;
}

}  // namespace

bool jog_joint(const Rig& rig, const std::filesystem::path& urdf, const JointName& joint, double deg, std::ostream& out,
               const std::atomic<bool>* interrupt) {
  // A target that is no angle (inf, nan, 1e308) would never be reached: refused before the line opens.
  if (!std::isfinite(deg) || std::abs(deg) > 360.0) {
    char got[32];
    std::snprintf(got, sizeof got, "%g", deg);
    throw ConfigError("--deg", 0, "", std::string("expected an angle within +-360 degrees, got ") + got);
  }
  SerialConnection c = connect_rig(rig, urdf);
  const auto limits = read_urdf_limits(urdf);
  const auto start = std::chrono::steady_clock::now();
  auto clock = [start] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
  std::vector<JointName> mapped;
  for (const auto& cap : c.backend->capabilities()) mapped.push_back(cap.joint);
  if (!limits.count(joint)) {
    std::string known;
    for (const auto& [name, l] : limits) known += (known.empty() ? "" : ", ") + name;
    throw ConfigError("--joint", 0, joint, "the head's URDF has no such joint (its joints: " + known + ")");
  }
  std::optional<std::map<JointName, double>> assumed;
  if (!c.backend->answers()) assumed.emplace();  // a one-way board: unknown pose, 0 deg
  SafeActuators safe(*c.backend, limits, mapped, {joint}, clock, SafetyOptions{}, assumed);
  const double target = deg2rad(deg);
  const double reachable = std::clamp(target, limits.at(joint).lower, limits.at(joint).upper);
  const auto caps = c.backend->capabilities();
  const auto cap = std::find_if(caps.begin(), caps.end(), [&](const auto& k) { return k.joint == joint; });
  if (cap != caps.end() && !cap->position_mode && cap->velocity_mode) {
    const bool done = jog_by_rate(safe, joint, target, reachable, limits.at(joint).velocity,
                                  std::max(cap->resolution, 0.0), rig.actuators.update_period, clock, out, interrupt);
    report_board(c, rig, out);
    return done;
  }
  // The ramp takes distance / speed; past that and a margin something is wrong, and the joint is stopped.
  const double deadline = std::abs(reachable - safe.sent(joint)) / limits.at(joint).velocity + 2.0;
  moving(out, joint, safe.sent(joint), reachable);
  while (std::abs(safe.sent(joint) - reachable) > 1e-9) {
    if ((interrupt && interrupt->load()) || clock() > deadline) {
      safe.stop();
      out << joint << ": stopped at " << rad2deg(safe.sent(joint)) << " deg ("
          << (clock() > deadline ? "the ramp overran its time" : "interrupted") << ")\n";
      report_board(c, rig, out);
      return false;
    }
    safe.write({{joint, CommandMode::position, target}});
    std::this_thread::sleep_for(std::chrono::duration<double>(rig.actuators.update_period));
  }
  out << joint << ": " << rad2deg(safe.sent(joint)) << " deg"
      << (reachable != target ? " (clamped to the URDF's limit)" : "") << " after " << clock() << " s\n";
  report_board(c, rig, out);
  return true;
}

}  // namespace gazelab
