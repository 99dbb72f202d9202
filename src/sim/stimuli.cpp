#include "gazelab/sim/stimuli.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

namespace gazelab {
namespace {

constexpr double kBallRadius = 0.0335;  // tennis ball, 67 mm
constexpr double kBallMass = 0.058;
constexpr double kFaceHalf = 0.1;  // the face texture spans 20 cm, about a head

void set_mocap(World& world, int mocap, const Eigen::Vector3d& p) {
  mjtNum* pos = world.data()->mocap_pos + 3 * mocap;
  pos[0] = p.x();
  pos[1] = p.y();
  pos[2] = p.z();
}

// How far along a slide that takes T seconds a body is at t: smoothstep from 0 to 1, at once for T <= 0.
double slide(double t, double T) {
  const double u = T > 0.0 ? std::clamp(t / T, 0.0, 1.0) : 1.0;
  return u * u * (3.0 - 2.0 * u);
}

int mocap_of(const World& world, const char* body) {
  const int id = world.body_id(body);
  if (id < 0) throw std::logic_error(std::string("stimulus body missing: ") + body);
  return world.model()->body_mocapid[id];
}

}  // namespace

Stimuli::Stimuli(StimulusSpec spec, std::uint64_t seed) : spec_(std::move(spec)), rng_(seed, "stimulus") {}

std::string Stimuli::mjcf(const StimulusSpec& spec) {
  std::ostringstream x;
  x.precision(9);
  // Emission keeps the ball's colour nearly even under the room lights, as a fluorescent felt ball looks.
  x << "<asset>\n"
       "  <material name=\"tennis_ball\" rgba=\"0.80 0.92 0.26 1\" emission=\"0.35\" specular=\"0.1\"/>\n"
       "  <material name=\"skin\" rgba=\"0.87 0.67 0.55 1\" emission=\"0.15\" specular=\"0.05\"/>\n"
       "  <material name=\"string\" rgba=\"0.9 0.9 0.9 1\"/>\n";
  if (spec.type == StimulusType::toy)
    x << "  <material name=\"toy\" rgba=\"" << spec.toy.rgb.x() << " " << spec.toy.rgb.y() << " " << spec.toy.rgb.z()
      << " 1\" emission=\"0.3\" specular=\"0.1\"/>\n";
  if (spec.type == StimulusType::face) {
    // A thin slab whose front (-x, facing the head) carries the face texture unmirrored, upright.
    const double h = kFaceHalf;
    x << "  <texture name=\"face\" type=\"2d\" file=\"face_astronaut.png\"/>\n"
         "  <material name=\"face\" texture=\"face\" emission=\"0.2\" specular=\"0.05\"/>\n"
         "  <mesh name=\"face_slab\" vertex=\"0 "
      << -h << " " << -h << "  0 " << h << " " << -h << "  0 " << h << " " << h << "  0 " << -h << " " << h << "  0.02 "
      << -h << " " << -h << "  0.02 " << h << " " << -h << "  0.02 " << h << " " << h << "  0.02 " << -h << " " << h
      << "\" texcoord=\"1 1  0 1  0 0  1 0  1 1  0 1  0 0  1 0\" "
         "face=\"0 2 1  0 3 2  4 5 6  4 6 7  0 1 5  0 5 4  1 2 6  1 6 5  2 3 7  2 7 6  3 0 4  3 4 7\"/>\n";
  }
  x << "</asset>\n<worldbody>\n";
  switch (spec.type) {
    case StimulusType::pendulum: {
      const double L = spec.pendulum.length;
      // The string has no mass, so the period is that of a ball on a string (2*pi*sqrt(L/g) up to the ball's
      // own inertia, 2/5 r^2/L^2 = 0.04% at 1 m).
      x << "  <body name=\"pendulum_anchor\" mocap=\"true\">\n"
           "    <geom type=\"box\" size=\"0.02 0.02 0.01\" rgba=\"0.3 0.3 0.3 1\" contype=\"0\" conaffinity=\"0\"/>\n"
           "    <body name=\"pendulum\">\n"
           "      <joint name=\"pendulum\" type=\"hinge\" axis=\"1 0 0\" damping=\"0\"/>\n"
           "      <geom name=\"pendulum_string\" type=\"capsule\" fromto=\"0 0 0 0 0 "
        << -(L - kBallRadius)
        << "\" size=\"0.0008\" mass=\"0\" material=\"string\" contype=\"0\" conaffinity=\"0\"/>\n"
           "      <geom name=\"pendulum_ball\" type=\"sphere\" pos=\"0 0 "
        << -L << "\" size=\"" << kBallRadius << "\" mass=\"" << kBallMass
        << "\" material=\"tennis_ball\" contype=\"0\" conaffinity=\"0\"/>\n"
           "      <site name=\"target\" pos=\"0 0 "
        << -L
        << "\" size=\"0.001\"/>\n"
           "    </body>\n  </body>\n";
      break;
    }
    case StimulusType::step:
      x << "  <body name=\"step_ball\" mocap=\"true\">\n"
           "    <geom name=\"step_ball\" type=\"sphere\" size=\""
        << kBallRadius
        << "\" material=\"tennis_ball\" contype=\"0\" conaffinity=\"0\"/>\n"
           "    <site name=\"target\" size=\"0.001\"/>\n  </body>\n";
      break;
    case StimulusType::face:
      x << "  <body name=\"face\" mocap=\"true\">\n"
           "    <geom name=\"face\" type=\"mesh\" mesh=\"face_slab\" material=\"face\" contype=\"0\" "
           "conaffinity=\"0\"/>\n"
           "    <geom name=\"face_skull\" type=\"ellipsoid\" size=\"0.09 0.085 0.11\" pos=\"0.1 0 0\" "
           "material=\"skin\" "
           "contype=\"0\" conaffinity=\"0\"/>\n"
           "    <site name=\"target\" size=\"0.001\"/>\n  </body>\n";
      break;
    case StimulusType::toy:
      x << "  <body name=\"toy\" mocap=\"true\">\n"
           "    <geom name=\"toy\" type=\"sphere\" size=\""
        << spec.toy.radius
        << "\" material=\"toy\" contype=\"0\" conaffinity=\"0\"/>\n"
           "    <site name=\"target\" size=\"0.001\"/>\n  </body>\n";
      break;
    case StimulusType::none:
      break;
  }
  if (spec.distractor.enabled) {
    x << "  <body name=\"distractor\" mocap=\"true\">\n"
         "    <geom name=\"distractor\" type=\"ellipsoid\" size=\"0.06 0.07 0.09\" material=\"skin\" contype=\"0\" "
         "conaffinity=\"0\"/>\n  </body>\n";
  }
  x << "</worldbody>\n";
  return x.str();
}

Eigen::Vector3d Stimuli::plane_point(double distance, const Eigen::Vector2d& uv) const {
  // u along the camera's x (image right), v against its y (image up).
  return reference_.position + reference_.rotation * Eigen::Vector3d(uv.x(), -uv.y(), distance);
}

void Stimuli::place(World& world, const CameraPose& reference, const Intrinsics& K) {
  reference_ = reference;
  target_site_ = mj_name2id(world.model(), mjOBJ_SITE, "target");
  auto pixel_point = [&](double distance, const Eigen::Vector2d& offset_px) -> Eigen::Vector3d {
    return reference_.position + reference_.rotation * (K.ray(K.centre() + offset_px) * distance);
  };
  switch (spec_.type) {
    case StimulusType::pendulum: {
      const auto& p = spec_.pendulum;
      const Eigen::Vector3d rest = pixel_point(p.distance, p.centre_px);
      set_mocap(world, mocap_of(world, "pendulum_anchor"), rest + Eigen::Vector3d(0, 0, p.length));
      // The swing plane is the world y-z plane; +angle moves the ball to +y, to the left in the image.
      const double lateral = p.amplitude_px / K.fx * p.distance;
      if (std::abs(lateral) >= p.length) throw std::invalid_argument("pendulum amplitude exceeds its length");
      const int j = mj_name2id(world.model(), mjOBJ_JOINT, "pendulum");
      world.data()->qpos[world.model()->jnt_qposadr[j]] = -std::asin(lateral / p.length);
      break;
    }
    case StimulusType::step:
      step_mocap_ = mocap_of(world, "step_ball");
      step_to_ = pixel_point(spec_.step.distance, spec_.step.offset_px);
      step_from_ = pixel_point(spec_.step.distance, spec_.step.offset_px + spec_.step.approach_px);
      break;
    case StimulusType::face:
      face_mocap_ = mocap_of(world, "face");
      walk_pos_ = Eigen::Vector2d::Zero();
      walk_vel_ = Eigen::Vector2d::Zero();
      walk_t_ = 0.0;
      break;
    case StimulusType::toy:
      toy_mocap_ = mocap_of(world, "toy");
      walk_pos_ = walk_vel_ = Eigen::Vector2d::Zero();
      walk_t_ = 0.0;
      jump_index_ = -1;
      break;
    case StimulusType::none:
      break;
  }
  if (spec_.distractor.enabled) distractor_mocap_ = mocap_of(world, "distractor");
  update(world, world.time());
  world.forward();
}

Eigen::Vector2d Stimuli::face_path(double t) {
  const auto& f = spec_.face;
  switch (f.path) {
    case PathType::line: {
      // There and back along the segment, at constant speed.
      const double phase = std::fmod(t / f.period, 1.0);
      const double s = phase < 0.5 ? 2.0 * phase : 2.0 - 2.0 * phase;
      return f.from + s * (f.to - f.from);
    }
    case PathType::circle: {
      const double a = 2.0 * std::numbers::pi * t / f.period;
      return f.centre + f.radius * Eigen::Vector2d(std::cos(a), std::sin(a));
    }
    case PathType::random_walk:
      return f.centre + walk(t, f.speed, f.radius);
  }
  return f.centre;
}

Eigen::Vector2d Stimuli::walk(double t, double speed, double radius) {
  // Ornstein-Uhlenbeck velocity (1 s correlation time) with the position held inside a disc by reflection.
  const double dt = t - walk_t_;
  walk_t_ = t;
  if (dt > 0.0) {
    const double tau = 1.0;
    const double sigma = speed * std::sqrt(2.0 / tau);
    for (int i = 0; i < 2; ++i)
      walk_vel_[i] += -walk_vel_[i] / tau * dt + sigma * std::sqrt(dt) * rng_.normal(0.0, 1.0);
    walk_pos_ += walk_vel_ * dt;
    const double r = walk_pos_.norm();
    if (r > radius) {
      const Eigen::Vector2d n = walk_pos_ / r;
      walk_pos_ = n * radius;
      walk_vel_ -= 2.0 * walk_vel_.dot(n) * n;
    }
  }
  return walk_pos_;
}

Eigen::Vector3d Stimuli::direction_point(const Eigen::Vector2d& deg, double distance) const {
  const double k = std::numbers::pi / 180.0;
  const Eigen::Vector3d ray(std::tan(deg.x() * k), -std::tan(deg.y() * k), 1.0);
  return reference_.position + reference_.rotation * (ray.normalized() * distance);
}

Eigen::Vector3d Stimuli::toy_position(double t) {
  const ToySpec& y = spec_.toy;
  switch (y.motion) {
    case ToySpec::Motion::still:
      return direction_point(y.at_deg, y.distance);
    case ToySpec::Motion::sweep: {
      const double phase = std::fmod(t / y.period, 1.0);
      const double s = phase < 0.5 ? 4.0 * phase - 1.0 : 3.0 - 4.0 * phase;  // -1 .. 1 .. -1
      return direction_point(y.at_deg + Eigen::Vector2d(s * y.amplitude_deg, 0.0), y.distance);
    }
    case ToySpec::Motion::jumps: {
      // A new place, uniform in the disc, every interval; the first one is slid into from the disc's edge.
      const long index = t < y.first_hold ? 0 : static_cast<long>(std::floor((t - y.first_hold) / y.interval));
      while (jump_index_ < index) {
        ++jump_index_;
        jump_from_ = jump_index_ == 0 ? Eigen::Vector2d(-y.field_deg, 0.0) : jump_to_;
        const double r = y.field_deg * std::sqrt(rng_.uniform(0.0, 1.0));
        const double a = rng_.uniform(0.0, 2.0 * std::numbers::pi);
        jump_to_ = r * Eigen::Vector2d(std::cos(a), std::sin(a));
      }
      const double u = index == 0 ? slide(t, y.approach_time) : 1.0;
      return direction_point(y.at_deg + jump_from_ + u * (jump_to_ - jump_from_), y.distance);
    }
    case ToySpec::Motion::wander: {
      // It slides in from the field's edge first (motion starts a colour tracker), then walks.
      if (t < y.approach_time)
        return direction_point(y.at_deg + (1.0 - slide(t, y.approach_time)) * Eigen::Vector2d(-y.field_deg, 0.0),
                               y.distance);
      const Eigen::Vector2d w = walk(t - y.approach_time, y.speed_deg_s, y.field_deg);
      const double d = y.distance + y.depth_range * std::sin(2.0 * std::numbers::pi * t / y.depth_period);
      return direction_point(y.at_deg + w, d);
    }
  }
  return direction_point(y.at_deg, y.distance);
}

void Stimuli::update(World& world, double t) {
  if (toy_mocap_ >= 0) set_mocap(world, toy_mocap_, toy_position(t));
  if (step_mocap_ >= 0) {
    // Smoothstep from the approach point to the place, then still.
    set_mocap(world, step_mocap_, step_from_ + slide(t, spec_.step.approach_time) * (step_to_ - step_from_));
  }
  if (face_mocap_ >= 0) set_mocap(world, face_mocap_, plane_point(spec_.face.distance, face_path(t)));
  if (distractor_mocap_ >= 0) {
    const auto& d = spec_.distractor;
    const double dir = d.to_u >= d.from_u ? 1.0 : -1.0;
    double u = d.from_u + dir * d.speed * std::max(0.0, t - d.start);
    if ((u - d.to_u) * dir > 0.0) u = d.to_u;
    set_mocap(world, distractor_mocap_, plane_point(d.distance, {u, d.v}));
  }
}

Eigen::Vector3d Stimuli::target_position(const World& world) const {
  const mjtNum* p = world.data()->site_xpos + 3 * target_site_;
  return {p[0], p[1], p[2]};
}

double Stimuli::target_radius() const {
  if (spec_.type == StimulusType::toy) return spec_.toy.radius;
  return spec_.type == StimulusType::face ? kFaceHalf : kBallRadius;
}

double Stimuli::pendulum_period_theory(const World& world) const {
  const mjtNum* g = world.model()->opt.gravity;
  const double gn = std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
  return 2.0 * std::numbers::pi * std::sqrt(spec_.pendulum.length / gn);
}

}  // namespace gazelab
