#include "vsss/sim/world.h"

#include <box2d/box2d.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "drive_model.h"
#include "overlap.h"
#include "vsss/sim/state_limits.h"

namespace vsss::sim {
namespace {

// Box2D 2.4 as packaged by Debian has a fixed polygon skin of 0.01 and a linear slop of 0.005 in
// its own length unit. One unit = 1 dm keeps the skin at 1 mm (1.3% of a robot's width).
constexpr double kUnitsPerMetre = 10.0;
// Placement tolerances: Box2D lets resting bodies touch through their 1 mm skin and 0.5 mm slop.
constexpr double kOverlapTolerance = 0.002;  // m
constexpr double kInsideTolerance = 0.001;   // m

b2Vec2 toB2(Vec2 v) {
  return {static_cast<float>(v.x * kUnitsPerMetre), static_cast<float>(v.y * kUnitsPerMetre)};
}
Vec2 fromB2(const b2Vec2& v) {
  return {v.x / kUnitsPerMetre, v.y / kUnitsPerMetre};
}

enum class Material : std::uintptr_t { Wall = 1, Robot = 2, Ball = 3 };

Material materialOf(b2Fixture* f) {
  return static_cast<Material>(f->GetUserData().pointer);
}

// Sets each contact's restitution from the pair of materials (Box2D would mix max(a, b)).
class RestitutionTable : public b2ContactListener {
 public:
  explicit RestitutionTable(const Restitution& r) : r_(r) {}
  void BeginContact(b2Contact* contact) override {
    const Material a = materialOf(contact->GetFixtureA());
    const Material b = materialOf(contact->GetFixtureB());
    contact->SetRestitution(static_cast<float>(pairValue(a, b)));
  }

 private:
  double pairValue(Material a, Material b) const {
    const bool ball = a == Material::Ball || b == Material::Ball;
    const bool wall = a == Material::Wall || b == Material::Wall;
    if (ball) return wall ? r_.ball_wall : r_.ball_robot;
    return wall ? r_.robot_wall : r_.robot_robot;
  }
  Restitution r_;
};

}  // namespace

struct World::Impl {
  SimConfig config;
  FieldModel field;
  RestitutionTable restitution;
  b2World b2{b2Vec2(0.0f, 0.0f)};
  std::array<std::array<b2Body*, kRobotsPerTeam>, kTeams> robots{};
  b2Body* ball = nullptr;
  detail::RobotDynamics dynamics{};
  WorldState state;
  bool goal_latched = false;  // the ball is in a goal that was already reported

  Impl(const SimConfig& c, const FieldModel& f) : config(c), field(f), restitution(c.restitution) {
    b2.SetContactListener(&restitution);
    createWalls();
    createBall();
    for (int t = 0; t < kTeams; ++t) {
      for (int i = 0; i < kRobotsPerTeam; ++i) robots[t][i] = createRobot();
    }
    // Box2D computes mass and inertia from density and shape; read them back in SI.
    const b2Body* r = robots[0][0];
    dynamics = {r->GetMass(), r->GetInertia() / (kUnitsPerMetre * kUnitsPerMetre)};
    applyPlacement(kickoffLineup(field));
    readState();
  }

  void createWalls() {
    b2BodyDef def;
    b2Body* walls = b2.CreateBody(&def);
    std::vector<b2Vec2> loop;
    for (Vec2 p : field.boundary()) loop.push_back(toB2(p));
    // A clockwise loop: Box2D chains collide on their right side, which faces into the field.
    b2ChainShape chain;
    chain.CreateLoop(loop.data(), static_cast<int>(loop.size()));
    b2FixtureDef fixture;
    fixture.shape = &chain;
    fixture.friction = static_cast<float>(config.wall_friction);
    fixture.userData.pointer = static_cast<std::uintptr_t>(Material::Wall);
    walls->CreateFixture(&fixture);
  }

  void createBall() {
    b2BodyDef def;
    def.type = b2_dynamicBody;
    def.bullet = true;         // continuous collision against robots as well as walls
    def.fixedRotation = true;  // top-down, the ball's spin does not matter
    ball = b2.CreateBody(&def);
    b2CircleShape circle;
    circle.m_radius = static_cast<float>(config.ball.radius * kUnitsPerMetre);
    b2FixtureDef fixture;
    fixture.shape = &circle;
    const double area = kPi * std::pow(config.ball.radius * kUnitsPerMetre, 2);
    fixture.density = static_cast<float>(config.ball.mass / area);
    fixture.friction = static_cast<float>(config.ball.friction);
    fixture.userData.pointer = static_cast<std::uintptr_t>(Material::Ball);
    ball->CreateFixture(&fixture);
  }

  b2Body* createRobot() {
    b2BodyDef def;
    def.type = b2_dynamicBody;
    b2Body* body = b2.CreateBody(&def);
    // The polygon's skin adds b2_polygonRadius around it: shrink the core so the outside is exact.
    const double half = config.robot.size / 2 * kUnitsPerMetre - b2_polygonRadius;
    b2PolygonShape box;
    box.SetAsBox(static_cast<float>(half), static_cast<float>(half));
    b2FixtureDef fixture;
    fixture.shape = &box;
    const double side = config.robot.size * kUnitsPerMetre;
    fixture.density = static_cast<float>(config.robot.mass / (side * side));
    fixture.friction = static_cast<float>(config.robot.body_friction);
    fixture.userData.pointer = static_cast<std::uintptr_t>(Material::Robot);
    body->CreateFixture(&fixture);
    return body;
  }

  void applyPlacement(const Placement& p) {
    if (p.ball) {
      ball->SetTransform(toB2(p.ball->position), 0.0f);
      ball->SetLinearVelocity(toB2(p.ball->velocity));
      ball->SetAwake(true);
      goal_latched = false;
    }
    for (int t = 0; t < kTeams; ++t) {
      for (int i = 0; i < kRobotsPerTeam; ++i) {
        const auto& pose = p.robots[t][i];
        if (!pose) continue;
        b2Body* body = robots[t][i];
        body->SetTransform(toB2(pose->position), static_cast<float>(pose->heading));
        body->SetLinearVelocity(b2Vec2(0.0f, 0.0f));
        body->SetAngularVelocity(0.0f);
        body->SetAwake(true);
        state.robots[t][i].wheel_left = state.robots[t][i].wheel_right = 0.0;
      }
    }
  }

  void readState() {
    state.ball.position = fromB2(ball->GetPosition());
    state.ball.velocity = fromB2(ball->GetLinearVelocity());
    for (int t = 0; t < kTeams; ++t) {
      for (int i = 0; i < kRobotsPerTeam; ++i) {
        const b2Body* body = robots[t][i];
        RobotState& r = state.robots[t][i];
        r.pose = {fromB2(body->GetPosition()), wrapAngle(body->GetAngle())};
        r.velocity = fromB2(body->GetLinearVelocity());
        r.angular_velocity = body->GetAngularVelocity();
      }
    }
  }

  void driveRobot(int t, int i, const WheelCommand& command, double h) {
    RobotState& r = state.robots[t][i];
    const WheelCommand c = r.enabled ? command : WheelCommand{};
    r.wheel_left = detail::motorStep(r.wheel_left, c.left, config.robot, h);
    r.wheel_right = detail::motorStep(r.wheel_right, c.right, config.robot, h);

    b2Body* body = robots[t][i];
    const bool moving = r.wheel_left != 0.0 || r.wheel_right != 0.0;
    if (!moving && !body->IsAwake()) return;  // a resting robot stays asleep

    const Pose pose{fromB2(body->GetPosition()), body->GetAngle()};
    const auto j = detail::tractionImpulses(pose, fromB2(body->GetLinearVelocity()),
                                            body->GetAngularVelocity(), r.wheel_left, r.wheel_right,
                                            config.robot, dynamics, config.gravity, h);
    const Vec2 forward = unitFromAngle(pose.heading);
    const Vec2 to_left_wheel = Vec2{-forward.y, forward.x} * (config.robot.wheel_track / 2);
    body->ApplyLinearImpulse(toB2(j.left), toB2(pose.position + to_left_wheel), moving);
    body->ApplyLinearImpulse(toB2(j.right), toB2(pose.position - to_left_wheel), moving);
  }

  // Rolling resistance: dv/dt = -(a + c v), never reversing the ball.
  void rollBall(double h) {
    const Vec2 v = fromB2(ball->GetLinearVelocity());
    const double speed = norm(v);
    if (speed == 0.0) return;
    const double slower = std::max(
        0.0, speed - (config.ball.rolling_deceleration + config.ball.linear_drag * speed) * h);
    ball->SetLinearVelocity(toB2(v * (slower / speed)));
  }

  bool allAsleep() const {
    if (ball->IsAwake()) return false;
    for (const auto& team : robots) {
      for (const b2Body* r : team) {
        if (r->IsAwake()) return false;
      }
    }
    return true;
  }

  std::optional<Side> detectGoal() {
    const Vec2 p = state.ball.position;
    const double past_line = std::abs(p.x) - field.halfLength();
    if (past_line < 0.0) goal_latched = false;
    const bool whole_ball_in =
        past_line > config.ball.radius && std::abs(p.y) < field.goal_width / 2;
    if (!whole_ball_in || goal_latched) return std::nullopt;
    goal_latched = true;
    const Side goal = p.x < 0 ? Side::Left : Side::Right;
    const Team defender = goal == Side::Left ? state.left_team : other(state.left_team);
    ++state.score.of(other(defender));
    return goal;
  }

  std::optional<std::string> check(const Placement& p) const;
};

World::World(const SimConfig& config, const FieldModel& field)
    : impl_(std::make_unique<Impl>(config, field)) {}
World::~World() = default;
World::World(World&&) noexcept = default;
World& World::operator=(World&&) noexcept = default;

const WorldState& World::state() const {
  return impl_->state;
}
const SimConfig& World::config() const {
  return impl_->config;
}
const FieldModel& World::field() const {
  return impl_->field;
}

StepEvents World::step(const Commands& commands) {
  Impl& w = *impl_;
  const double h = w.config.dt / w.config.substeps;
  for (int s = 0; s < w.config.substeps; ++s) {
    for (int t = 0; t < kTeams; ++t) {
      for (int i = 0; i < kRobotsPerTeam; ++i) w.driveRobot(t, i, commands[t][i], h);
    }
    w.rollBall(h);
    // With every body asleep a Box2D step changes nothing (stoppages, idle teams): skip it.
    if (w.allAsleep()) continue;
    w.b2.Step(static_cast<float>(h), w.config.velocity_iterations, w.config.position_iterations);
  }
  ++w.state.tick;
  w.state.time = static_cast<double>(w.state.tick) * w.config.dt;
  w.readState();
  return {w.detectGoal()};
}

namespace {

std::string describe(Team t, int id) {
  return std::string(toString(t)) + " robot " + std::to_string(id);
}

std::string at(Vec2 p) {
  char buf[64];
  std::snprintf(buf, sizeof buf, " at (%.3f, %.3f)", p.x, p.y);
  return buf;
}

}  // namespace

namespace {

struct Body {
  std::string name;
  Pose pose;
  bool is_ball;
  bool moved;
};

// Checks the moved bodies against the field and every pair with at least one moved body.
std::optional<std::string> checkBodies(const std::vector<Body>& bodies, const FieldModel& field,
                                       const SimConfig& config) {
  const double side = config.robot.size, radius = config.ball.radius;
  for (const Body& b : bodies) {
    if (!b.moved) continue;
    if (!std::isfinite(b.pose.position.x) || !std::isfinite(b.pose.position.y) ||
        !std::isfinite(b.pose.heading)) {
      return b.name + " has a non-finite position or heading";
    }
    bool inside = true;
    if (b.is_ball) {
      inside = field.contains(b.pose.position, radius - kInsideTolerance);
    } else {
      for (Vec2 c : detail::squareCorners(b.pose, side)) {
        inside = inside && field.contains(c, -kInsideTolerance);
      }
    }
    if (!inside) return b.name + at(b.pose.position) + " is outside the field";
  }
  for (std::size_t a = 0; a < bodies.size(); ++a) {
    for (std::size_t b = a + 1; b < bodies.size(); ++b) {
      if (!bodies[a].moved && !bodies[b].moved) continue;
      const double depth = bodies[a].is_ball
                               ? detail::circleSquarePenetration(bodies[a].pose.position, radius,
                                                                 bodies[b].pose, side)
                               : detail::squarePenetration(bodies[a].pose, bodies[b].pose, side);
      if (depth > kOverlapTolerance) {
        return bodies[a].name + at(bodies[a].pose.position) + " overlaps " + bodies[b].name +
               at(bodies[b].pose.position);
      }
    }
  }
  return std::nullopt;
}

// The bodies of `p`; with `state`, the bodies `p` leaves out are added where they stand.
std::vector<Body> bodiesOf(const Placement& p, const WorldState* state) {
  std::vector<Body> bodies;
  if (p.ball || state) {
    bodies.push_back({"ball",
                      {p.ball ? p.ball->position : state->ball.position, 0.0},
                      true,
                      p.ball.has_value()});
  }
  for (int t = 0; t < kTeams; ++t) {
    for (int i = 0; i < kRobotsPerTeam; ++i) {
      const auto& pose = p.robots[t][i];
      if (!pose && !state) continue;
      bodies.push_back({describe(static_cast<Team>(t), i), pose ? *pose : state->robots[t][i].pose,
                        false, pose.has_value()});
    }
  }
  return bodies;
}

}  // namespace

std::optional<std::string> World::Impl::check(const Placement& p) const {
  return checkBodies(bodiesOf(p, &state), field, config);
}

std::optional<std::string> checkLayout(const Placement& p, const FieldModel& field,
                                       const SimConfig& config) {
  return checkBodies(bodiesOf(p, nullptr), field, config);
}

std::optional<std::string> World::checkPlacement(const Placement& p) const {
  return impl_->check(p);
}

void World::place(const Placement& p) {
  requirePossiblePlacement(p, impl_->field);  // the world's boundary: state_limits.h
  if (auto why = impl_->check(p)) throw PlacementError("impossible placement: " + *why);
  impl_->applyPlacement(p);
  impl_->readState();
}

void World::setRobotEnabled(Team t, int id, bool enabled) {
  impl_->state.robot(t, id).enabled = enabled;
}
void World::setScore(const Score& s) {
  impl_->state.score = s;
}
void World::setLeftTeam(Team t) {
  impl_->state.left_team = t;
}

Placement kickoffLineup(const FieldModel& field, Team left) {
  Placement p;
  p.ball = BallState{{0.0, 0.0}, {0.0, 0.0}};
  const double gk = field.halfLength() - 0.075;  // goalkeeper 7.5 cm in front of its goal line
  for (Team t : {Team::Blue, Team::Yellow}) {
    const double s = t == left ? -1.0 : 1.0;  // the side this team defends
    const double facing = t == left ? 0.0 : kPi;
    p.robot(t, 0) = Pose{{s * gk, 0.0}, facing};
    p.robot(t, 1) = Pose{{s * 0.20, 0.0}, facing};
    p.robot(t, 2) = Pose{{s * 0.40, 0.0}, facing};
  }
  return p;
}

}  // namespace vsss::sim
