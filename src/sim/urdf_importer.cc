#include "sim/urdf_importer.h"

#include <urdf_parser/urdf_parser.h>

#include <Eigen/Eigenvalues>
#include <cctype>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

namespace snav::sim {
namespace {

[[noreturn]] void refuse(const std::string& file, const std::string& element,
                         const std::string& why, const std::string& fix) {
  throw std::invalid_argument(file + ": " + (element.empty() ? "" : element + ": ") + why +
                              (fix.empty() ? "" : " (fix: " + fix + ")"));
}

Pose3 to_pose(const urdf::Pose& p) {
  Pose3 out;
  out.pos = {p.position.x, p.position.y, p.position.z};
  double x, y, z, w;
  p.rotation.getQuaternion(x, y, z, w);
  out.quat = {w, x, y, z};
  return out;
}

using Vec = std::array<double, 3>;
using Quat = std::array<double, 4>;

Vec rotate(const Quat& q, const Vec& v) {
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  const Vec t = {2 * (y * v[2] - z * v[1]), 2 * (z * v[0] - x * v[2]), 2 * (x * v[1] - y * v[0])};
  return {v[0] + w * t[0] + (y * t[2] - z * t[1]), v[1] + w * t[1] + (z * t[0] - x * t[2]),
          v[2] + w * t[2] + (x * t[1] - y * t[0])};
}

Quat multiply(const Quat& a, const Quat& b) {
  return {a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3],
          a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],
          a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1],
          a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0]};
}

// Pose of a frame given in `parent` composed onto the parent's world pose.
Pose3 compose(const Pose3& parent, const Pose3& child) {
  Pose3 out;
  const Vec r = rotate(parent.quat, child.pos);
  out.pos = {parent.pos[0] + r[0], parent.pos[1] + r[1], parent.pos[2] + r[2]};
  out.quat = multiply(parent.quat, child.quat);
  return out;
}

}  // namespace

namespace {

/// Why an inertia tensor {ixx, iyy, izz, ixy, ixz, iyz} is not one of a physical body (empty
/// when it is): every entry finite, principal moments >= 0 (> 0 with mass) and each at most
/// the sum of the other two (the triangle inequality MuJoCo's compiler enforces; found by fuzzing).
std::string inertia_problem(double mass, const std::array<double, 6>& in) {
  for (double v : in)
    if (!std::isfinite(v)) return "has an entry that is not a finite number";
  Eigen::Matrix3d m;
  m << in[0], in[3], in[4], in[3], in[1], in[5], in[4], in[5], in[2];
  const Eigen::Vector3d p = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(m).eigenvalues();
  const double tol = 1e-9 * std::max(1.0, p.cwiseAbs().maxCoeff());
  if (p.minCoeff() < -tol) return "has a negative principal moment";
  // A body with mass needs every principal moment above MuJoCo's mjMINVAL (1e-15).
  if (mass > 0 && p.minCoeff() <= 1e-15)
    return "has a zero principal moment for a mass of " + std::to_string(mass) + " kg";
  for (int k = 0; k < 3; ++k)
    if (p[k] > p[(k + 1) % 3] + p[(k + 2) % 3] + tol)
      return "violates the triangle inequality of principal moments (A + B >= C)";
  return {};
}

}  // namespace

RobotModel import_urdf_text(const std::string& xml, const std::string& file) {
  urdf::ModelInterfaceSharedPtr model;
  try {
    model = urdf::parseURDF(xml);
  } catch (const std::exception& e) {
    refuse(file, "", std::string("not a valid URDF: ") + e.what(), "check the XML");
  }
  if (!model)
    refuse(file, "", "not a valid URDF (urdfdom could not parse it)",
           "check the XML and every link/joint");
  if (!model->getRoot())
    refuse(file, "", "the URDF has no root link", "give the robot one root link");

  RobotModel robot;
  robot.name = model->getName();
  robot.source = file;
  std::map<std::string, Pose3> world;  // link frames in the root frame

  // Depth-first from the root: parents before children.
  struct Item {
    urdf::LinkConstSharedPtr link;
    int parent;
  };
  std::vector<Item> stack{{model->getRoot(), -1}};
  bool any_mesh = false;
  int skipped_meshes = 0;  // collision meshes: not loaded, so they cannot be wheels
  while (!stack.empty()) {
    const Item it = stack.back();
    stack.pop_back();
    RobotBody body;
    body.link = it.link->name;
    body.parent = it.parent;
    Pose3 here;
    if (const auto& j = it.link->parent_joint) {
      body.origin = to_pose(j->parent_to_joint_origin_transform);
      here = compose(world.at(j->parent_link_name), body.origin);
      switch (j->type) {
        case urdf::Joint::FIXED:
          break;
        case urdf::Joint::CONTINUOUS:
        case urdf::Joint::REVOLUTE:
          body.joint = j->name;
          body.axis = {j->axis.x, j->axis.y, j->axis.z};
          break;
        default:
          refuse(file, "joint " + j->name,
                 "joint type not supported for a ground robot (only fixed, continuous, revolute)",
                 "make it fixed");
      }
    }
    world[body.link] = here;
    if (const auto& in = it.link->inertial) {
      body.mass = in->mass;
      body.inertial_origin = to_pose(in->origin);
      body.inertia = {in->ixx, in->iyy, in->izz, in->ixy, in->ixz, in->iyz};
      if (!(in->mass >= 0) || !std::isfinite(in->mass))
        refuse(file, "link " + body.link, "inertial mass is negative or not a number",
               "give a mass >= 0 kg");
      if (const std::string why = inertia_problem(body.mass, body.inertia); !why.empty())
        refuse(file, "link " + body.link, "inertia " + why,
               "give the link's inertia tensor about its centre of mass (kg m^2)");
    }
    int k = 0;
    for (const auto& c : it.link->collision_array) {
      if (!c || !c->geometry) continue;
      RobotGeom g;
      g.name = body.link + "_col" + std::to_string(k++);
      g.origin = to_pose(c->origin);
      switch (c->geometry->type) {
        case urdf::Geometry::BOX: {
          const auto* b = static_cast<const urdf::Box*>(c->geometry.get());
          g.shape = GeomShape::Box;
          g.size = {b->dim.x, b->dim.y, b->dim.z};
          break;
        }
        case urdf::Geometry::CYLINDER: {
          const auto* y = static_cast<const urdf::Cylinder*>(c->geometry.get());
          g.shape = GeomShape::Cylinder;
          g.size = {y->radius, y->length, 0};
          break;
        }
        case urdf::Geometry::SPHERE: {
          const auto* s = static_cast<const urdf::Sphere*>(c->geometry.get());
          g.shape = GeomShape::Sphere;
          g.size = {s->radius, 0, 0};
          break;
        }
        default:
          robot.warnings.push_back(file + ": link " + body.link +
                                   ": a mesh collision is not supported; skipped");
          ++skipped_meshes;
          continue;
      }
      for (double v : g.size)
        if (!std::isfinite(v) || v < 0)
          refuse(file, "link " + body.link, "collision size is not a finite length", "");
      body.geoms.push_back(g);
    }
    for (const auto& v : it.link->visual_array)
      if (v && v->geometry && v->geometry->type == urdf::Geometry::MESH) any_mesh = true;
    const int index = static_cast<int>(robot.bodies.size());
    robot.bodies.push_back(body);
    for (auto c = it.link->child_links.rbegin(); c != it.link->child_links.rend(); ++c)
      stack.push_back({*c, index});
  }
  if (any_mesh)
    robot.warnings.push_back(
        file +
        ": visual meshes are not loaded (package:// paths are not resolved here); "
        "the collision geometry is drawn instead");

  // The driven wheels: continuous joints with a collision cylinder on the joint axis,
  // the axis across the robot (root y), one on each side.
  struct Wheel {
    std::string joint;
    double radius, y, x, z, speed, effort;
    int body;
  };
  std::vector<Wheel> wheels;
  for (std::size_t b = 0; b < robot.bodies.size(); ++b) {
    RobotBody& body = robot.bodies[b];
    if (body.joint.empty()) continue;
    const auto j = model->getJoint(body.joint);
    if (j->type != urdf::Joint::CONTINUOUS) continue;
    const Pose3& w = world.at(body.link);
    const Vec axis_world = rotate(w.quat, body.axis);
    if (std::abs(axis_world[1]) < 0.95) continue;  // not across the robot
    for (RobotGeom& g : body.geoms) {
      if (g.shape != GeomShape::Cylinder) continue;
      const Vec cyl_axis = rotate(w.quat, rotate(g.origin.quat, {0, 0, 1}));
      if (std::abs(cyl_axis[0] * axis_world[0] + cyl_axis[1] * axis_world[1] +
                   cyl_axis[2] * axis_world[2]) < 0.95)
        continue;
      g.wheel = true;
      wheels.push_back({body.joint, g.size[0], w.pos[1], w.pos[0], w.pos[2],
                        j->limits ? j->limits->velocity : 0.0, j->limits ? j->limits->effort : 0.0,
                        static_cast<int>(b)});
      break;
    }
  }
  if (wheels.size() != 2)
    refuse(file, "robot " + robot.name,
           "not a differential drive: found " + std::to_string(wheels.size()) +
               " driven wheel(s) (continuous joints across the robot with a collision cylinder), "
               "need 2" +
               (skipped_meshes ? "; " + std::to_string(skipped_meshes) +
                                     " collision mesh(es) were skipped (meshes are not loaded)"
                               : std::string()),
           "give two continuous wheel joints, axis across the robot, each child link with a "
           "collision cylinder");
  const Wheel& a = wheels[0];
  const Wheel& b = wheels[1];
  if ((a.y > 0) == (b.y > 0))
    refuse(file, "robot " + robot.name, "both driven wheels are on the same side",
           "put one wheel each side of the base");
  const Wheel& left = a.y > 0 ? a : b;
  const Wheel& right = a.y > 0 ? b : a;
  if (std::abs(left.radius - right.radius) > 1e-3)
    refuse(file, "joint " + right.joint, "the wheels' radii differ", "use wheels of one radius");
  robot.drive = {left.joint,
                 right.joint,
                 left.radius,
                 left.y - right.y,
                 std::min(left.speed, right.speed),
                 std::min(left.effort, right.effort),
                 0.5 * (left.x + right.x),
                 0.5 * (left.z + right.z)};

  // Footprint about the axle centre: the farthest horizontal reach of any geom's bounding sphere.
  for (const RobotBody& body : robot.bodies) {
    for (const RobotGeom& g : body.geoms) {
      const Pose3 gp = compose(world.at(body.link), g.origin);
      const double reach = g.shape == GeomShape::Box        ? 0.5 * std::hypot(g.size[0], g.size[1])
                           : g.shape == GeomShape::Cylinder ? std::max(g.size[0], 0.5 * g.size[1])
                                                            : g.size[0];
      robot.footprint_radius = std::max(
          robot.footprint_radius, std::hypot(gp.pos[0] - robot.drive.axle_x, gp.pos[1]) + reach);
    }
  }
  // The lidar's frame (REP 105 calls it base_scan); without one the scan comes from the root.
  for (const RobotBody& b : robot.bodies) {
    std::string lower = b.link;
    for (char& ch : lower) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    if (lower.find("scan") != std::string::npos || lower.find("lidar") != std::string::npos ||
        lower.find("laser") != std::string::npos) {
      robot.scan_link = b.link;
      break;
    }
  }
  if (robot.scan_link.empty()) robot.scan_link = robot.bodies.front().link;
  return robot;
}

RobotModel import_urdf(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument(path + ": cannot open the URDF (fix: check the path)");
  std::stringstream ss;
  ss << in.rdbuf();
  return import_urdf_text(ss.str(), path);
}

}  // namespace snav::sim
