#pragma once
// What a robot is, as its URDF says: links with mass, inertia and collision geometry, joined
// by joints. Loaded with urdfdom; no robot geometry or mass lives in C++ code.

#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

namespace faultbench::robots {

// A primitive shape in its own frame (URDF conventions: box centred; cylinder along z).
struct Geometry {
  enum class Kind { kBox, kCylinder, kSphere, kMesh };
  Kind kind = Kind::kBox;
  Eigen::Vector3d box_size = Eigen::Vector3d::Zero();  // m, full edge lengths
  double radius = 0.0;                                 // m, cylinder and sphere
  double length = 0.0;                                 // m, cylinder along its z axis
  std::string mesh_filename;                           // mesh only (not simulated)
};

// A shape placed in its link: X_LS is the shape frame in the link frame.
struct PlacedGeometry {
  Eigen::Isometry3d X_LS = Eigen::Isometry3d::Identity();
  Geometry geometry;
};

// Mass properties of a link: X_LI is the inertial frame (origin at the centre of mass).
struct Inertial {
  double mass = 0.0;  // kg
  Eigen::Isometry3d X_LI = Eigen::Isometry3d::Identity();
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  // kg m^2, about the CoM, frame I
};

struct Link {
  std::string name;
  std::optional<Inertial> inertial;
  std::vector<PlacedGeometry> collisions;
  std::vector<PlacedGeometry> visuals;
};

struct Joint {
  enum class Type { kFixed, kContinuous, kRevolute, kPrismatic, kFloating, kPlanar };
  std::string name;
  Type type = Type::kFixed;
  std::string parent_link;
  std::string child_link;
  Eigen::Isometry3d X_PJ = Eigen::Isometry3d::Identity();  // joint (= child) frame in parent
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();         // unit axis, joint frame
  double effort_limit = 0.0;                               // N m (revolute), 0 = unset
  double velocity_limit = 0.0;                             // rad/s, 0 = unset
};

// A robot's kinematic tree as read from URDF.
class RobotModel {
 public:
  // Reads and validates a URDF file; throws base::InputError naming the file and the link or
  // joint at fault.
  static RobotModel from_urdf_file(const std::string& path);
  // The same for URDF text; source_name names it in messages.
  static RobotModel from_urdf_string(const std::string& xml, const std::string& source_name);

  const std::string& name() const { return name_; }
  const std::string& root_link() const { return root_link_; }
  const std::string& source() const { return source_; }
  const std::vector<Link>& links() const { return links_; }
  const std::vector<Joint>& joints() const { return joints_; }
  // Throws base::InputError when absent.
  const Link& link(const std::string& name) const;
  const Joint& joint(const std::string& name) const;
  bool has_link(const std::string& name) const;
  // The pose of a link in the root link's frame, through the joints at their zero position.
  Eigen::Isometry3d X_RootL(const std::string& link_name) const;
  // Total mass of all links (kg).
  double total_mass() const;

 private:
  std::string name_;
  std::string root_link_;
  std::string source_;
  std::vector<Link> links_;
  std::vector<Joint> joints_;
};

}  // namespace faultbench::robots
