#include "snav/sim/urdf_importer.h"

#include <console_bridge/console.h>
#include <tinyxml2.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "snav/os/input_file.h"
#include "snav/sgraph/text.h"

namespace snav::sim {
namespace {

[[noreturn]] void refuse(const std::string& file, const std::string& element,
                         const std::string& why, const std::string& fix) {
  throw std::invalid_argument(file + ": " + (element.empty() ? "" : element + ": ") + why +
                              (fix.empty() ? "" : " (fix: " + fix + ")"));
}

// What a ground robot in this simulator can be. MuJoCo 2.2.2 reads the scene with tinyxml2,
// which refuses elements nested deeper than 100: each link below the root is one more
// level (a chain of 97 links was the most that loaded), so the link tree may be kMaxDepth deep.
constexpr std::size_t kMaxLinks = 256;  // MuJoCo's time per step grows with the bodies
constexpr int kMaxDepth = 64;           // links from the root to a leaf, both included
constexpr double kMinLength = 1e-4;     // m: collision sizes, radii and lengths
constexpr double kMaxLength = 10.0;     // m: the same
constexpr double kMaxReach = 10.0;      // m: how far any link frame, inertial or collision centre
                                        // may lie from the root (MuJoCo's inertia goes singular
                                        // for parts kilometres away)
constexpr double kMaxMass = 1e4;        // kg per link: above, MuJoCo's factorisation fails
                                        // beside the wheels' grams, or the robot never moves

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", v);
  return b;
}

// The joint tree as the XML states it, checked before urdfdom builds it: urdfdom links every
// joint's child under its parent whatever the shape, so a joint whose child is its own
// ancestor, or a link with two parent joints, gives a graph that a walk from the root never
// leaves. The XML is read with tinyxml2 too, which also bounds the nesting depth (urdfdom's
// TinyXML recurses without a limit and overflows the stack on deep input).
void check_joint_tree(const std::string& xml, const std::string& file) {
  tinyxml2::XMLDocument doc;
  if (doc.Parse(xml.data(), xml.size()) != tinyxml2::XML_SUCCESS)
    refuse(file, "",
           "not a valid URDF: XML error on line " + std::to_string(doc.ErrorLineNum()) + ": " +
               doc.ErrorName(),
           "check the XML");
  const tinyxml2::XMLElement* robot = doc.FirstChildElement("robot");
  if (!robot) return;  // urdfdom says so
  const char* robot_name = robot->Attribute("name");
  // Names become MJCF names and reach messages: a control character would make the scene
  // XML ill-formed and could drive the terminal that shows an error.
  const auto check_name = [&file](const char* kind, const tinyxml2::XMLElement* e) {
    const char* name = e->Attribute("name");
    if (!name) return;
    if (const std::string why = sgraph::name_problem(name); !why.empty())
      refuse(file, std::string(kind) + " " + sgraph::printable(name),
             "the name " + why + " (line " + std::to_string(e->GetLineNum()) + ")",
             "use printable UTF-8 in names");
  };
  check_name("robot", robot);
  for (auto* l = robot->FirstChildElement("link"); l; l = l->NextSiblingElement("link"))
    check_name("link", l);
  for (auto* j = robot->FirstChildElement("joint"); j; j = j->NextSiblingElement("joint"))
    check_name("joint", j);
  std::size_t links = 0;
  for (auto* l = robot->FirstChildElement("link"); l; l = l->NextSiblingElement("link")) ++links;
  if (links > kMaxLinks)
    refuse(file, std::string("robot ") + (robot_name ? robot_name : ""),
           "has " + std::to_string(links) + " links; at most " + std::to_string(kMaxLinks) +
               " are supported",
           "merge the links fixed to one another into one link");
  // child link -> (joint, parent link)
  std::map<std::string, std::pair<std::string, std::string>> parent_of;
  for (auto* j = robot->FirstChildElement("joint"); j; j = j->NextSiblingElement("joint")) {
    const char* name = j->Attribute("name");
    const auto* pe = j->FirstChildElement("parent");
    const auto* ce = j->FirstChildElement("child");
    const char* parent = pe ? pe->Attribute("link") : nullptr;
    const char* child = ce ? ce->Attribute("link") : nullptr;
    if (!name || !parent || !child) continue;  // urdfdom refuses these
    if (std::string(parent) == child)
      refuse(file, std::string("joint ") + name,
             std::string("link ") + child + " is its own parent",
             "give the joint a parent link other than its child");
    const auto [it, fresh] = parent_of.emplace(child, std::pair{std::string(name), parent});
    if (!fresh)
      refuse(file, std::string("link ") + child,
             "is the child of two joints, " + it->second.first + " and " + name +
                 " (a URDF is a tree: one parent joint per link)",
             "remove one of the two joints or give it another child link");
  }
  // Walk up from each link; meeting the walk's own path again is a cycle.
  std::map<std::string, int> state;  // 1: on the current path, 2: leads to a root
  for (const auto& start : parent_of) {
    std::vector<std::string> path;
    std::string at = start.first;
    for (;;) {
      const int st = state[at];
      if (st == 2) break;
      if (st == 1) {
        // The cycle, parent to child: path holds it child to parent from `at` on.
        std::string links_of_cycle = at, joints;
        for (auto p = path.rbegin(); p != path.rend(); ++p) {
          links_of_cycle += " -> " + *p;
          joints += (joints.empty() ? "" : ", ") + parent_of.at(*p).first;
          if (*p == at) break;
        }
        refuse(file, "joint " + parent_of.at(at).first,
               "the joints " + joints + " form a cycle of links " + links_of_cycle +
                   " (a URDF is a tree)",
               "remove one joint of the cycle");
      }
      state[at] = 1;
      path.push_back(at);
      const auto up = parent_of.find(at);
      if (up == parent_of.end()) break;
      at = up->second.second;
    }
    for (const std::string& p : path) state[p] = 2;
  }
}

// Collects what urdfdom logs as an error while it parses on this thread. urdfdom logs a
// value it cannot read (`inf`, `nan`, a box size of two numbers) and goes on without the
// element, so a chassis can lose its collision box and import with a smaller footprint:
// any error it logs refuses the file. Everything else goes to the handler in use before.
class UrdfdomErrors : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char* filename,
           int line) override {
    if (std::this_thread::get_id() == parser_ &&
        level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) {
      if (errors_.size() < 4) errors_.push_back(text);
      return;
    }
    if (previous_ && level >= forward_from_) previous_->log(text, level, filename, line);
  }

  /// urdfdom's model of `xml` and the errors it logged; one parse at a time in the process
  /// (console_bridge has one handler for all threads).
  static urdf::ModelInterfaceSharedPtr parse(const std::string& xml,
                                             std::vector<std::string>& errors) {
    static std::mutex mutex;
    static UrdfdomErrors handler;  // never destroyed: console_bridge keeps a pointer to it
    std::lock_guard<std::mutex> lock(mutex);
    handler.errors_.clear();
    handler.parser_ = std::this_thread::get_id();
    handler.previous_ = console_bridge::getOutputHandler();
    handler.forward_from_ = console_bridge::getLogLevel();
    // Errors must reach the handler even where logging was turned off.
    if (handler.forward_from_ > console_bridge::CONSOLE_BRIDGE_LOG_ERROR)
      console_bridge::setLogLevel(console_bridge::CONSOLE_BRIDGE_LOG_ERROR);
    console_bridge::useOutputHandler(&handler);
    struct Restore {
      ~Restore() {
        console_bridge::restorePreviousOutputHandler();
        console_bridge::setLogLevel(handler.forward_from_);
      }
    } restore;
    urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(xml);
    errors = handler.errors_;
    return model;
  }

 private:
  std::thread::id parser_;
  std::vector<std::string> errors_;
  console_bridge::OutputHandler* previous_ = nullptr;
  console_bridge::LogLevel forward_from_ = console_bridge::CONSOLE_BRIDGE_LOG_WARN;
};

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
  check_joint_tree(xml, file);
  urdf::ModelInterfaceSharedPtr model;
  std::vector<std::string> errors;
  try {
    model = UrdfdomErrors::parse(xml, errors);
  } catch (const std::exception& e) {
    refuse(file, "", std::string("not a valid URDF: ") + e.what(), "check the XML");
  }
  if (!errors.empty()) {
    std::string all;
    for (const std::string& e : errors) all += (all.empty() ? "" : "; ") + e;
    refuse(file, "", "not a valid URDF: urdfdom: " + all,
           "correct what urdfdom names: every number a finite decimal, a box size three "
           "numbers, every attribute URDF requires present");
  }
  if (!model)
    refuse(file, "", "not a valid URDF (urdfdom could not parse it)",
           "check the XML and every link/joint");
  if (!model->getRoot())
    refuse(file, "", "the URDF has no root link", "give the robot one root link");
  if (model->links_.size() > kMaxLinks)  // as check_joint_tree, should the two XML readers differ
    refuse(file, "robot " + model->getName(),
           "has " + std::to_string(model->links_.size()) + " links; at most " +
               std::to_string(kMaxLinks) + " are supported",
           "merge the links fixed to one another into one link");

  RobotModel robot;
  robot.name = model->getName();
  robot.source = file;
  std::map<std::string, Pose3> world;  // link frames in the root frame

  // Depth-first from the root: parents before children.
  struct Item {
    urdf::LinkConstSharedPtr link;
    int parent;
    int depth;  // the root is 1
  };
  std::vector<Item> stack{{model->getRoot(), -1, 1}};
  bool any_mesh = false;
  int skipped_meshes = 0;  // collision meshes: not loaded, so they cannot be wheels
  while (!stack.empty()) {
    const Item it = stack.back();
    stack.pop_back();
    RobotBody body;
    body.link = it.link->name;
    body.parent = it.parent;
    // A link met twice is not in a tree: refused, never walked again (check_joint_tree
    // refuses such files first; this keeps the walk finite whatever urdfdom built).
    if (world.count(body.link))
      refuse(file, "link " + body.link, "is reached twice from the root (a URDF is a tree)",
             "give the link one parent joint");
    if (it.depth > kMaxDepth)
      refuse(file, "link " + body.link,
             "lies " + std::to_string(it.depth) +
                 " links deep in the tree (the root is 1); at "
                 "most " +
                 std::to_string(kMaxDepth) + " are supported (MuJoCo nests the bodies)",
             "attach it nearer the root, or merge the links fixed to one another");
    Pose3 here;
    if (const auto& j = it.link->parent_joint) {
      body.origin = to_pose(j->parent_to_joint_origin_transform);
      const auto parent = world.find(j->parent_link_name);
      if (parent == world.end() || it.parent < 0 ||
          robot.bodies[it.parent].link != j->parent_link_name)
        refuse(file, "link " + body.link,
               "its parent joint " + j->name + " does not join it to the link above it",
               "give the link one parent joint");
      here = compose(parent->second, body.origin);
      switch (j->type) {
        case urdf::Joint::FIXED:
          break;
        case urdf::Joint::CONTINUOUS:
        case urdf::Joint::REVOLUTE: {
          body.joint = j->name;
          // urdfdom keeps the axis as written; MuJoCo needs a direction.
          const double n =
              std::sqrt(j->axis.x * j->axis.x + j->axis.y * j->axis.y + j->axis.z * j->axis.z);
          if (!std::isfinite(n) || n < 1e-9)
            refuse(file, "joint " + j->name, "the axis has no direction (length 0 or not finite)",
                   "give <axis xyz=...> a unit vector, e.g. 0 1 0");
          body.axis = {j->axis.x / n, j->axis.y / n, j->axis.z / n};
          break;
        }
        default:
          refuse(file, "joint " + j->name,
                 "joint type not supported for a ground robot (only fixed, continuous, revolute)",
                 "make it fixed");
      }
    }
    world[body.link] = here;
    // Every part near the root: what lies kilometres away makes MuJoCo's inertia singular.
    auto near_root = [&](const Pose3& p, const std::string& what) {
      const double d = std::sqrt(p.pos[0] * p.pos[0] + p.pos[1] * p.pos[1] + p.pos[2] * p.pos[2]);
      if (!(d <= kMaxReach))
        refuse(file, "link " + body.link,
               what + " lies " + num(d) + " m from the root link; at most " + num(kMaxReach) +
                   " m is plausible for a ground robot",
               "check the origin xyz (metres) of the link's joint and elements");
    };
    near_root(here, "its frame");
    if (const auto& in = it.link->inertial) {
      body.mass = in->mass;
      body.inertial_origin = to_pose(in->origin);
      body.inertia = {in->ixx, in->iyy, in->izz, in->ixy, in->ixz, in->iyz};
      if (!(in->mass >= 0) || !std::isfinite(in->mass))
        refuse(file, "link " + body.link, "inertial mass is negative or not a number",
               "give a mass >= 0 kg");
      if (in->mass > kMaxMass)
        refuse(file, "link " + body.link,
               "inertial mass " + num(in->mass) + " kg is implausible for a ground robot's link",
               "give a mass in [0, " + num(kMaxMass) + "] kg");
      near_root(compose(here, body.inertial_origin), "its centre of mass");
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
      // MuJoCo refuses a size of 0; below 0.1 mm or above 10 m it is a unit slip.
      const int dims = g.shape == GeomShape::Box ? 3 : g.shape == GeomShape::Cylinder ? 2 : 1;
      static const char* const kDims[3][3] = {{"box size x", "box size y", "box size z"},
                                              {"cylinder radius", "cylinder length", ""},
                                              {"sphere radius", "", ""}};
      for (int d = 0; d < dims; ++d)
        if (!(g.size[d] >= kMinLength && g.size[d] <= kMaxLength))
          refuse(file, "link " + body.link,
                 std::string("collision ") + kDims[static_cast<int>(g.shape)][d] + " = " +
                     num(g.size[d]) + " m is not a plausible length",
                 "give a length in [" + num(kMinLength) + ", " + num(kMaxLength) + "] m");
      near_root(compose(here, g.origin), "collision " + g.name + "'s centre");
      body.geoms.push_back(g);
    }
    for (const auto& v : it.link->visual_array)
      if (v && v->geometry && v->geometry->type == urdf::Geometry::MESH) any_mesh = true;
    const int index = static_cast<int>(robot.bodies.size());
    robot.bodies.push_back(body);
    for (auto c = it.link->child_links.rbegin(); c != it.link->child_links.rend(); ++c)
      stack.push_back({*c, index, it.depth + 1});
  }
  if (robot.bodies.size() != model->links_.size())
    refuse(file, "robot " + robot.name,
           std::to_string(model->links_.size() - robot.bodies.size()) +
               " link(s) are not joined to the root link " + robot.bodies.front().link,
           "join every link to the tree with one parent joint");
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
  std::vector<const Wheel*> lefts, rights;
  for (const Wheel& w : wheels) (w.y > 0 ? lefts : rights).push_back(&w);
  if (wheels.size() < 2)
    refuse(file, "robot " + robot.name,
           "not a differential drive: found " + std::to_string(wheels.size()) +
               " driven wheel(s) (continuous joints across the robot with a collision cylinder), "
               "need one or more each side" +
               (skipped_meshes ? "; " + std::to_string(skipped_meshes) +
                                     " collision mesh(es) were skipped (meshes are not loaded)"
                               : std::string()),
           "give two continuous wheel joints, axis across the robot, each child link with a "
           "collision cylinder");
  if (lefts.empty() || rights.empty())
    refuse(file, "robot " + robot.name, "every driven wheel is on the same side",
           "put wheels on each side of the base");
  if (lefts.size() != rights.size())
    refuse(file, "robot " + robot.name,
           std::to_string(lefts.size()) + " driven wheel(s) on the left, " +
               std::to_string(rights.size()) + " on the right",
           "give each side as many driven wheels");
  // Front to back, so that joint lists read the same way for every robot.
  const auto front_first = [](const Wheel* p, const Wheel* q) { return p->x > q->x; };
  std::sort(lefts.begin(), lefts.end(), front_first);
  std::sort(rights.begin(), rights.end(), front_first);
  // An absent limit is 0 and takes the scene's default; a given one must be usable, not
  // silently replaced.
  for (const Wheel& wheel : wheels) {
    const Wheel* w = &wheel;
    const auto limits = model->getJoint(w->joint)->limits;
    if (!limits) continue;
    if (!(limits->effort > 0 && std::isfinite(limits->effort)))
      refuse(file, "joint " + w->joint,
             "a driven wheel's effort limit is " + num(limits->effort) + " N m; it must be > 0",
             "give <limit effort=...> the motor's torque in N m, or leave the limit out for "
             "the scene's wheel torque");
    if (!(limits->velocity > 0 && std::isfinite(limits->velocity)))
      refuse(
          file, "joint " + w->joint,
          "a driven wheel's velocity limit is " + num(limits->velocity) + " rad/s; it must be > 0",
          "give <limit velocity=...> the wheel's top speed in rad/s, or leave the limit out "
          "for the scene's wheel speed");
  }
  for (const Wheel& w : wheels)
    if (std::abs(w.radius - wheels.front().radius) > 1e-3)
      refuse(file, "joint " + w.joint, "the wheels' radii differ", "use wheels of one radius");
  DiffDrive& drive = robot.drive;
  drive.wheel_radius = wheels.front().radius;
  double left_y = 0, right_y = 0;
  for (const Wheel* w : lefts) drive.left_joints.push_back(w->joint), left_y += w->y;
  for (const Wheel* w : rights) drive.right_joints.push_back(w->joint), right_y += w->y;
  drive.separation = left_y / lefts.size() - right_y / rights.size();
  drive.wheelbase = lefts.front()->x - lefts.back()->x;
  drive.turning_separation =
      drive.separation * (1 + std::pow(drive.wheelbase / drive.separation, 2));
  // The weakest wheel's limit holds for its side; a wheel without one (0) does not lift it.
  const auto lowest = [](double a, double b) { return a <= 0 ? b : b <= 0 ? a : std::min(a, b); };
  for (const Wheel& w : wheels) {
    drive.max_wheel_speed = lowest(drive.max_wheel_speed, w.speed);
    drive.max_torque = lowest(drive.max_torque, w.effort);
    drive.axle_x += w.x / wheels.size();
    drive.axle_z += w.z / wheels.size();
  }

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
  std::string text;
  try {
    text = os::read_input_file(path, "URDF");
  } catch (const os::InputFileError& e) {
    // "cannot open the URDF": the phrase the bad-input table and users know.
    if (e.reason().rfind("cannot open", 0) == 0)
      throw std::invalid_argument(path + ": cannot open the URDF (" + e.reason() + ")");
    throw;
  }
  RobotModel robot = import_urdf_text(text, path);
  robot.profile = load_robot_profile(path);
  return robot;
}

}  // namespace snav::sim
