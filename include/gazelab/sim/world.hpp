#pragma once
// The simulated world: one MuJoCo model (head + room + stimuli) and its data, stepped in lockstep by the Runner.

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "gazelab/core/joint.hpp"

namespace gazelab {

struct SceneSpec {
  std::filesystem::path models_dir;  // holds scenes/ and textures/
  std::filesystem::path head_file;   // an MJCF file whose joints are named by role
  std::string stimulus_mjcf;         // <asset> and <worldbody> children added to the scene
  double timestep = 0.001;           // seconds
};

struct CameraPose {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  // columns: camera x (right), y (down), z (forward)
};

// What a head file declares, read once: for checking scenarios and for the hardware loop without a simulation.
struct HeadDescription {
  std::map<JointRole, std::pair<double, double>> ranges;  // joint range per role the head has, rad
  std::map<std::string, double> camera_fovy;             // rad, by camera name
  int offscreen_width = 0;                               // <visual><global offwidth offheight>
  int offscreen_height = 0;
  bool has_role(JointRole role) const { return ranges.count(role) > 0; }
};

class World {
 public:
  explicit World(const SceneSpec& spec);  // throws ConfigError naming the head file on a bad model
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  // Loads a head file alone; throws ConfigError with MuJoCo's line and element for a bad one.
  static HeadDescription describe_head(const std::filesystem::path& head_file);

  const mjModel* model() const { return model_; }
  mjModel* model() { return model_; }
  mjData* data() { return data_; }
  const mjData* data() const { return data_; }
  double time() const { return data_->time; }
  double timestep() const { return model_->opt.timestep; }

  void step();
  void forward();

  std::vector<JointRole> roles() const;  // roles the head has, in kAllRoles order
  bool has_role(JointRole role) const { return joint_id(role) >= 0; }
  int joint_id(JointRole role) const;    // -1 where the head lacks the role
  int actuator_id(JointRole role) const;
  double joint_position(JointRole role) const;
  double joint_velocity(JointRole role) const;
  void set_joint_position(JointRole role, double q);  // teleport (with zero velocity); call forward() after

  int camera_id(const std::string& name) const;      // -1 if absent
  CameraPose camera_pose(int camera) const;          // in OpenCV camera axes
  double camera_fovy(int camera) const;              // radians
  int body_id(const std::string& name) const;        // -1 if absent
  Eigen::Vector3d body_position(int body) const;

 private:
  mjModel* model_ = nullptr;
  mjData* data_ = nullptr;
  std::vector<int> joint_of_role_;
  std::vector<int> actuator_of_role_;
};

}  // namespace gazelab
