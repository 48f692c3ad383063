#include "robots/robot_model.h"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Eigenvalues>
#include <cstdio>

#include "base/error.h"
#include "base/file_bytes.h"
#include "base/utf8.h"

namespace faultbench::robots {

namespace {

// Collects urdfdom's console messages so a parse error can name what went wrong.
class CapturingOutputHandler : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN) {
      if (!text_.empty()) text_ += "; ";
      text_ += text;
    }
  }
  const std::string& text() const { return text_; }

 private:
  std::string text_;
};

Eigen::Isometry3d to_isometry(const urdf::Pose& pose) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  X.linear() =
      Eigen::Quaterniond(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z)
          .normalized()
          .toRotationMatrix();
  return X;
}

Geometry to_geometry(const urdf::Geometry& g, const std::string& where) {
  Geometry out;
  switch (g.type) {
    case urdf::Geometry::BOX: {
      const auto& box = static_cast<const urdf::Box&>(g);
      out.kind = Geometry::Kind::kBox;
      out.box_size = Eigen::Vector3d(box.dim.x, box.dim.y, box.dim.z);
      if (out.box_size.minCoeff() <= 0.0) throw base::InputError(where + ": box size must be > 0");
      break;
    }
    case urdf::Geometry::CYLINDER: {
      const auto& cyl = static_cast<const urdf::Cylinder&>(g);
      out.kind = Geometry::Kind::kCylinder;
      out.radius = cyl.radius;
      out.length = cyl.length;
      if (out.radius <= 0.0 || out.length <= 0.0) {
        throw base::InputError(where + ": cylinder radius and length must be > 0");
      }
      break;
    }
    case urdf::Geometry::SPHERE: {
      out.kind = Geometry::Kind::kSphere;
      out.radius = static_cast<const urdf::Sphere&>(g).radius;
      if (out.radius <= 0.0) throw base::InputError(where + ": sphere radius must be > 0");
      break;
    }
    case urdf::Geometry::MESH:
      out.kind = Geometry::Kind::kMesh;
      out.mesh_filename = static_cast<const urdf::Mesh&>(g).filename;
      break;
  }
  return out;
}

Joint::Type to_joint_type(int type, const std::string& where) {
  switch (type) {
    case urdf::Joint::FIXED:
      return Joint::Type::kFixed;
    case urdf::Joint::CONTINUOUS:
      return Joint::Type::kContinuous;
    case urdf::Joint::REVOLUTE:
      return Joint::Type::kRevolute;
    case urdf::Joint::PRISMATIC:
      return Joint::Type::kPrismatic;
    case urdf::Joint::FLOATING:
      return Joint::Type::kFloating;
    case urdf::Joint::PLANAR:
      return Joint::Type::kPlanar;
    default:
      throw base::InputError(where + ": unknown joint type");
  }
}

constexpr double kMaxLinkMass = 10000.0;  // kg

Inertial to_inertial(const urdf::Inertial& in, const std::string& where) {
  Inertial out;
  out.mass = in.mass;
  out.X_LI = to_isometry(in.origin);
  out.inertia << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
  // Above 10 t a link sinks through a floor the solver holds at 2 ms steps; no mobile robot's
  // link weighs that.
  if (!(out.mass > 0.0 && out.mass <= kMaxLinkMass)) {
    throw base::InputError(where + ": mass must be > 0 and at most " +
                           std::to_string(static_cast<int>(kMaxLinkMass)) + " kg");
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(out.inertia);
  const Eigen::Vector3d& d = eig.eigenvalues();
  // A physical inertia is positive definite and obeys the triangle inequality.
  if (d.minCoeff() <= 0.0 || d(0) + d(1) < d(2) * (1 - 1e-9)) {
    throw base::InputError(where +
                           ": inertia is not physically valid (must be positive "
                           "definite with Ixx + Iyy >= Izz for every ordering)");
  }
  return out;
}

}  // namespace

RobotModel RobotModel::from_urdf_file(const std::string& path) {
  return from_urdf_string(base::read_input_file(path, "URDF file"), path);
}

RobotModel RobotModel::from_urdf_string(const std::string& xml, const std::string& source_name) {
  // TinyXML, under urdfdom, reads past the end of text cut inside a multi-byte character.
  if (const std::optional<std::size_t> at = base::first_invalid_utf8(xml)) {
    char byte[8];
    std::snprintf(byte, sizeof byte, "0x%02x", static_cast<unsigned char>(xml[*at]));
    throw base::InputError(source_name + ":" + base::line_and_column(xml, *at) +
                           ": invalid URDF: not UTF-8 text (byte " + byte + ")");
  }
  CapturingOutputHandler handler;
  console_bridge::useOutputHandler(&handler);
  urdf::ModelInterfaceSharedPtr urdf_model = urdf::parseURDF(xml);
  console_bridge::restorePreviousOutputHandler();
  if (!urdf_model) {
    throw base::InputError(source_name + ": invalid URDF: " +
                           (handler.text().empty() ? "parse failed" : handler.text()));
  }

  RobotModel model;
  model.name_ = urdf_model->getName();
  model.source_ = source_name;
  model.root_link_ = urdf_model->getRoot()->name;
  for (const auto& [name, link] : urdf_model->links_) {
    const std::string where = source_name + ": link '" + name + "'";
    Link out;
    out.name = name;
    if (link->inertial) out.inertial = to_inertial(*link->inertial, where);
    for (const auto& c : link->collision_array) {
      if (!c->geometry) throw base::InputError(where + ": collision without geometry");
      out.collisions.push_back({to_isometry(c->origin), to_geometry(*c->geometry, where)});
    }
    for (const auto& v : link->visual_array) {
      if (!v->geometry) throw base::InputError(where + ": visual without geometry");
      out.visuals.push_back({to_isometry(v->origin), to_geometry(*v->geometry, where)});
    }
    model.links_.push_back(std::move(out));
  }
  for (const auto& [name, joint] : urdf_model->joints_) {
    const std::string where = source_name + ": joint '" + name + "'";
    Joint out;
    out.name = name;
    out.type = to_joint_type(joint->type, where);
    out.parent_link = joint->parent_link_name;
    out.child_link = joint->child_link_name;
    out.X_PJ = to_isometry(joint->parent_to_joint_origin_transform);
    out.axis = Eigen::Vector3d(joint->axis.x, joint->axis.y, joint->axis.z);
    if (out.type != Joint::Type::kFixed) {
      if (out.axis.norm() < 1e-9) throw base::InputError(where + ": axis must be non-zero");
      out.axis.normalize();
    }
    if (joint->limits) {
      out.effort_limit = joint->limits->effort;
      out.velocity_limit = joint->limits->velocity;
    }
    model.joints_.push_back(std::move(out));
  }
  return model;
}

bool RobotModel::has_link(const std::string& name) const {
  for (const Link& l : links_) {
    if (l.name == name) return true;
  }
  return false;
}

const Link& RobotModel::link(const std::string& name) const {
  for (const Link& l : links_) {
    if (l.name == name) return l;
  }
  throw base::InputError(source_ + ": no link named '" + name + "'");
}

const Joint& RobotModel::joint(const std::string& name) const {
  for (const Joint& j : joints_) {
    if (j.name == name) return j;
  }
  throw base::InputError(source_ + ": no joint named '" + name + "'");
}

Eigen::Isometry3d RobotModel::X_RootL(const std::string& link_name) const {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  std::string current = link_name;
  (void)link(link_name);  // throws for an unknown link
  while (current != root_link_) {
    const Joint* parent = nullptr;
    for (const Joint& j : joints_) {
      if (j.child_link == current) parent = &j;
    }
    if (parent == nullptr) throw base::InputError(source_ + ": link '" + current + "' is detached");
    X = parent->X_PJ * X;
    current = parent->parent_link;
  }
  return X;
}

double RobotModel::total_mass() const {
  double m = 0.0;
  for (const Link& l : links_) m += l.inertial ? l.inertial->mass : 0.0;
  return m;
}

}  // namespace faultbench::robots
