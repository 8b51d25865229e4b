#include "vsss/sim/world.h"

#include <box2d/box2d.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>
#include <vector>

#include "drive_model.h"
#include "overlap.h"
#include "vsss/sim/physics_profiles.h"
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

// Sets each contact's restitution and friction from the pair of materials (Box2D would mix
// max(a, b) and sqrt(a b)), and notes each ball-wall impact for the ball's spin model.
class ContactTable : public b2ContactListener {
 public:
  // A ball-wall contact about to be solved: the wall's normal into the field and the ball's
  // velocity before the solver, both in metres.
  struct WallHit {
    Vec2 normal;
    Vec2 velocity;
  };

  explicit ContactTable(const SimConfig& c) : c_(c) {}
  void BeginContact(b2Contact* contact) override {
    const Material a = materialOf(contact->GetFixtureA());
    const Material b = materialOf(contact->GetFixtureB());
    contact->SetRestitution(static_cast<float>(restitution(a, b)));
    contact->SetFriction(static_cast<float>(friction(a, b)));
  }
  void PreSolve(b2Contact* contact, const b2Manifold*) override {
    const Material a = materialOf(contact->GetFixtureA());
    const Material b = materialOf(contact->GetFixtureB());
    const bool ball_wall = (a == Material::Ball && b == Material::Wall) ||
                           (a == Material::Wall && b == Material::Ball);
    if (!ball_wall || contact->GetManifold()->pointCount == 0) return;
    b2WorldManifold wm;
    contact->GetWorldManifold(&wm);
    // Box2D's normal points from fixture A to fixture B.
    const Vec2 n = Vec2{wm.normal.x, wm.normal.y} * (a == Material::Wall ? 1.0 : -1.0);
    b2Body* ball =
        (a == Material::Ball ? contact->GetFixtureA() : contact->GetFixtureB())->GetBody();
    const b2Vec2 v = ball->GetLinearVelocity();
    const Vec2 velocity{v.x / kUnitsPerMetre, v.y / kUnitsPerMetre};
    if (dot(velocity, n) >= 0.0) return;  // resting or leaving: no impact
    for (const WallHit& h : hits) {
      if (dot(h.normal, n) > 0.999) return;  // this wall is already noted in this step
    }
    hits.push_back({n, velocity});
  }

  std::vector<WallHit> hits;  // of the current physics step

 private:
  double restitution(Material a, Material b) const {
    const bool ball = a == Material::Ball || b == Material::Ball;
    const bool wall = a == Material::Wall || b == Material::Wall;
    if (ball) return wall ? c_.restitution.ball_wall : c_.restitution.ball_robot;
    return wall ? c_.restitution.robot_wall : c_.restitution.robot_robot;
  }
  double friction(Material a, Material b) const {
    const bool ball = a == Material::Ball || b == Material::Ball;
    const bool wall = a == Material::Wall || b == Material::Wall;
    // The ball's wall friction acts on its spin, which Box2D does not know: World applies it.
    if (ball) return wall ? 0.0 : c_.friction.ball_robot;
    return wall ? c_.friction.robot_wall : c_.friction.robot_robot;
  }
  const SimConfig& c_;
};

}  // namespace

struct World::Impl {
  SimConfig config;
  FieldModel field;
  ContactTable contacts;
  std::unique_ptr<b2World> b2;     // rebuilt by solveFirst()
  Team solved_first = Team::Blue;  // whose robots Box2D created first
  int full_placements = 0;         // placements of every robot since the start
  std::array<std::array<b2Body*, kRobotsPerTeam>, kTeams> robots{};
  b2Body* ball = nullptr;
  detail::RobotDynamics dynamics{};
  WorldState state;
  bool goal_latched = false;  // the ball is in a goal that was already reported
  // The ball's spin as the speed of its surface over the floor (equal to its velocity when it
  // rolls), and how long a placed ball still flies before it lands.
  Vec2 ball_roll{};
  double ball_flight = 0.0;   // s
  double ball_landing = 0.0;  // m/s, the vertical speed it will land with
  // Commands given but not yet acting (command latency): a ring of whole ticks.
  std::vector<Commands> delayed;
  std::size_t delayed_next = 0;

  Impl(const SimConfig& c, const FieldModel& f) : config(c), field(f), contacts(config) {
    const long latency_ticks = std::lround(config.robot.command_latency / config.dt);
    delayed.assign(static_cast<std::size_t>(std::max(0L, latency_ticks)), Commands{});
    solved_first = config.body_order == 2 ? Team::Yellow : Team::Blue;
    createBodies();
    // Box2D computes mass and inertia from density and shape; read them back in SI.
    const b2Body* r = robots[0][0];
    dynamics = {r->GetMass(), r->GetInertia() / (kUnitsPerMetre * kUnitsPerMetre)};
    applyPlacement(kickoffLineup(field));
    readState();
  }

  void createWalls() {
    b2BodyDef def;
    b2Body* walls = b2->CreateBody(&def);
    std::vector<b2Vec2> loop;
    for (Vec2 p : field.boundary()) loop.push_back(toB2(p));
    // A clockwise loop: Box2D chains collide on their right side, which faces into the field.
    b2ChainShape chain;
    chain.CreateLoop(loop.data(), static_cast<int>(loop.size()));
    b2FixtureDef fixture;
    fixture.shape = &chain;
    fixture.friction = 0.0f;  // each contact's friction comes from ContactTable
    fixture.userData.pointer = static_cast<std::uintptr_t>(Material::Wall);
    walls->CreateFixture(&fixture);
  }

  void createBall() {
    b2BodyDef def;
    def.type = b2_dynamicBody;
    def.bullet = true;         // continuous collision against robots as well as walls
    def.fixedRotation = true;  // its spin is modelled in ball_roll, not by Box2D
    ball = b2->CreateBody(&def);
    b2CircleShape circle;
    circle.m_radius = static_cast<float>(config.ball.radius * kUnitsPerMetre);
    b2FixtureDef fixture;
    fixture.shape = &circle;
    const double area = kPi * std::pow(config.ball.radius * kUnitsPerMetre, 2);
    fixture.density = static_cast<float>(config.ball.mass / area);
    fixture.friction = 0.0f;
    fixture.userData.pointer = static_cast<std::uintptr_t>(Material::Ball);
    ball->CreateFixture(&fixture);
  }

  b2Body* createRobot() {
    b2BodyDef def;
    def.type = b2_dynamicBody;
    b2Body* body = b2->CreateBody(&def);
    // The polygon's skin adds b2_polygonRadius around it: shrink the core so the outside is exact.
    const double half = config.robot.size / 2 * kUnitsPerMetre - b2_polygonRadius;
    b2PolygonShape box;
    box.SetAsBox(static_cast<float>(half), static_cast<float>(half));
    b2FixtureDef fixture;
    fixture.shape = &box;
    const double side = config.robot.size * kUnitsPerMetre;
    fixture.density = static_cast<float>(config.robot.mass / (side * side));
    fixture.friction = 0.0f;
    fixture.userData.pointer = static_cast<std::uintptr_t>(Material::Robot);
    body->CreateFixture(&fixture);
    // Box2D's mass leaves out the skin: set the cube's own mass and inertia (m s^2 / 6).
    b2MassData mass;
    mass.mass = static_cast<float>(config.robot.mass);
    mass.center = b2Vec2(0.0f, 0.0f);
    mass.I = static_cast<float>(config.robot.mass * side * side / 6);
    body->SetMassData(&mass);
    return body;
  }

  // A new Box2D world holding the walls, the ball, then solved_first's robots and the other
  // team's. Box2D solves bodies and contacts in an order set by creation
  // (docs/SIM.md#solver-order).
  void createBodies() {
    b2 = std::make_unique<b2World>(b2Vec2(0.0f, 0.0f));
    b2->SetContactListener(&contacts);
    createWalls();
    createBall();
    for (Team t : {solved_first, other(solved_first)}) {
      for (int i = 0; i < kRobotsPerTeam; ++i) robots[index(t)][i] = createRobot();
    }
  }

  // What createBodies() cannot rebuild by itself: each dynamic body's pose, velocities and
  // whether it is awake, in Box2D's own floats.
  struct BodyState {
    b2Vec2 position, velocity;
    float angle = 0.0f, angular_velocity = 0.0f;
    bool awake = true;
  };
  static BodyState saveBody(const b2Body* b) {
    return {b->GetPosition(), b->GetLinearVelocity(), b->GetAngle(), b->GetAngularVelocity(),
            b->IsAwake()};
  }
  static void restoreBody(b2Body* b, const BodyState& s) {
    b->SetTransform(s.position, s.angle);
    b->SetLinearVelocity(s.velocity);
    b->SetAngularVelocity(s.angular_velocity);
    b->SetAwake(s.awake);
  }

  // Recreates every body with `first`'s robots created first, each keeping its state bit for
  // bit; Box2D's contact cache (warm starting) and sleep timers start afresh.
  void solveFirst(Team first) {
    const BodyState ball_state = saveBody(ball);
    std::array<std::array<BodyState, kRobotsPerTeam>, kTeams> robot_states{};
    for (int t = 0; t < kTeams; ++t) {
      for (int i = 0; i < kRobotsPerTeam; ++i) robot_states[t][i] = saveBody(robots[t][i]);
    }
    solved_first = first;
    createBodies();
    restoreBody(ball, ball_state);
    for (int t = 0; t < kTeams; ++t) {
      for (int i = 0; i < kRobotsPerTeam; ++i) restoreBody(robots[t][i], robot_states[t][i]);
    }
  }

  // Each placement of every robot (a restart) hands the first place to the other team, so that
  // each team is solved first for every other stretch of play.
  void alternateOrder(const Placement& p) {
    for (const auto& team : p.robots) {
      for (const auto& pose : team) {
        if (!pose) return;
      }
    }
    ++full_placements;
    if (config.body_order == 0) solveFirst(full_placements % 2 == 0 ? Team::Blue : Team::Yellow);
  }

  void applyPlacement(const Placement& p) {
    if (p.ball) {
      ball->SetTransform(toB2(p.ball->position), 0.0f);
      ball->SetLinearVelocity(toB2(p.ball->velocity));
      ball->SetAwake(true);
      goal_latched = false;
      ball_roll = {};  // placed without spin, dropped from placement_drop
      ball_landing = std::sqrt(2 * config.gravity * config.ball.placement_drop);
      ball_flight = ball_landing / config.gravity;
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
        for (Commands& c : delayed) c[t][i] = WheelCommand{};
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
        // What the wheels' encoders read: the floor speed under each wheel, in rad/s.
        const double forward = dot(r.velocity, unitFromAngle(r.pose.heading));
        const double turn = r.angular_velocity * config.robot.wheel_track / 2;
        r.wheel_left = (forward - turn) / config.robot.wheel_radius;
        r.wheel_right = (forward + turn) / config.robot.wheel_radius;
      }
    }
  }

  void driveRobot(int t, int i, const WheelCommand& command, double h) {
    const RobotState& r = state.robots[t][i];
    const WheelCommand c = r.enabled ? command : WheelCommand{};
    const double left = detail::motorTarget(c.left, config.robot);
    const double right = detail::motorTarget(c.right, config.robot);

    b2Body* body = robots[t][i];
    const bool moving = left != 0.0 || right != 0.0;
    if (!moving && !body->IsAwake()) return;  // a resting robot stays asleep

    const Vec2 position = fromB2(body->GetPosition());
    const Vec2 forward = unitFromAngle(body->GetAngle());
    const auto j = detail::driveImpulses(forward, fromB2(body->GetLinearVelocity()),
                                         body->GetAngularVelocity(), left, right, config.robot,
                                         dynamics, config.gravity, h);
    const Vec2 to_left_wheel = Vec2{-forward.y, forward.x} * (config.robot.wheel_track / 2);
    body->ApplyLinearImpulse(toB2(j.left), toB2(position + to_left_wheel), moving);
    body->ApplyLinearImpulse(toB2(j.right), toB2(position - to_left_wheel), moving);
    body->ApplyLinearImpulseToCenter(toB2(j.centre), moving);
  }

  // The floor under the ball: flight after a placement, sliding friction while its spin does not
  // match its speed, then rolling resistance dv/dt = -(a + c v), never reversing the ball.
  void rollBall(double h) {
    const BallModel& b = config.ball;
    Vec2 v = fromB2(ball->GetLinearVelocity());
    Vec2 u = ball_roll;
    if (ball_flight > 0.0) {
      ball_flight -= h;
      if (ball_flight > 0.0) return;
      // Landing: the floor's impulse, (1 + e) m v_z, gives friction to stop the slip.
      slide(v, u, b.floor_friction * (1 + b.floor_restitution) * ball_landing);
    }
    slide(v, u, b.floor_friction * config.gravity * h);
    const double speed = norm(v);
    if (speed < b.stop_speed) {
      v = u = {};
    } else if (norm(v - u) < 1e-12) {
      const double slower =
          std::max(0.0, speed - (b.rolling_deceleration + b.linear_drag * speed) * h);
      v = u = v * (slower / speed);
    }
    ball_roll = u;
    const Vec2 before = fromB2(ball->GetLinearVelocity());
    if (v.x != before.x || v.y != before.y) ball->SetLinearVelocity(toB2(v));
  }

  // Sliding friction with at most `dv` of speed change (m/s): the floor slows the ball by dv
  // against its slip and, a solid sphere, spins its surface up by 5/2 dv, until they match at
  // 5/7 v + 2/7 u.
  static void slide(Vec2& v, Vec2& u, double dv) {
    const Vec2 slip = v - u;
    const double s = norm(slip);
    if (s == 0.0) return;
    if (3.5 * dv >= s) {
      v = u = v * (5.0 / 7.0) + u * (2.0 / 7.0);
      return;
    }
    const Vec2 dir = slip * (1.0 / s);
    v = v - dir * dv;
    u = u + dir * (2.5 * dv);
  }

  // After a physics step, the wall's friction on the ball of each impact: the tangential speed
  // sticks (losing up to 2/7, as far as friction (1 + e) m v_n allows) and the spin keeps the
  // profile's fractions.
  void wallSpin() {
    const BallModel& b = config.ball;
    for (const ContactTable::WallHit& hit : contacts.hits) {
      const Vec2 n = hit.normal;
      const double approach = -dot(hit.velocity, n);
      Vec2 v = fromB2(ball->GetLinearVelocity());
      const Vec2 v_normal = n * dot(v, n);
      const Vec2 v_along = v - v_normal;
      const double along = norm(v_along);
      if (along > 0.0) {
        const double loss = std::min(
            b.wall_friction * (1 + config.restitution.ball_wall) * approach, along * 2.0 / 7.0);
        v = v_normal + v_along * ((along - loss) / along);
      }
      ball->SetLinearVelocity(toB2(v));
      // Rolling into the wall, the ball's surface rubs up it: the friction lifts the ball (a
      // sticking sphere gets 2/7 of the slip) and it flies until it lands again.
      const double climb = std::min(b.wall_friction * (1 + config.restitution.ball_wall) * approach,
                                    std::max(0.0, -dot(ball_roll, n)) * 2.0 / 7.0);
      if (climb > 0.0) {
        ball_landing = ball_flight > 0.0 ? std::max(ball_landing, climb) : climb;
        ball_flight = std::max(ball_flight, 2 * climb / config.gravity);
      }
      const Vec2 u_normal = n * dot(ball_roll, n);
      ball_roll =
          u_normal * b.wall_spin_kept_normal + (ball_roll - u_normal) * b.wall_spin_kept_along;
    }
    contacts.hits.clear();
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

  // Before Box2D moves the bodies: every velocity finite and below the world's limits (Box2D's
  // time-of-impact loop never ends on a NaN or 1e38 m/s).
  void requireBoundedVelocities() const {
    const auto speedOf = [](const b2Body* b) {
      const b2Vec2 v = b->GetLinearVelocity();
      return std::hypot(double{v.x}, double{v.y}) / kUnitsPerMetre;  // m/s
    };
    char why[160];
    const double ball_speed = speedOf(ball);
    if (!(ball_speed <= StateLimits::kMaxBallSpeed)) {  // also NaN
      std::snprintf(why, sizeof why, "the ball moves at %.3g m/s, more than the %.3g m/s possible",
                    ball_speed, StateLimits::kMaxBallSpeed);
      impossible(why, "ball.");
    }
    for (int t = 0; t < kTeams; ++t) {
      for (int i = 0; i < kRobotsPerTeam; ++i) {
        const b2Body* r = robots[t][i];
        const double speed = speedOf(r), turn = std::fabs(r->GetAngularVelocity());
        if (!(speed <= StateLimits::kMaxRobotSpeed) || !(turn <= StateLimits::kMaxAngularSpeed)) {
          std::snprintf(why, sizeof why,
                        " moves at %.3g m/s turning at %.3g rad/s, beyond the %.3g m/s and %.3g "
                        "rad/s possible",
                        speed, turn, StateLimits::kMaxRobotSpeed, StateLimits::kMaxAngularSpeed);
          impossible(robotName(static_cast<Team>(t), i) + why, "robot.");
        }
      }
    }
  }

  // After a tick: every body finite, inside the field and within state_limits.h. Every tick:
  // the robot's name is built only for the message of a state that fails.
  void requirePossibleState() const {
    if (auto why = checkBallState(state.ball, field)) impossible(*why, "ball.");
    for (Team t : {Team::Blue, Team::Yellow}) {
      for (int i = 0; i < kRobotsPerTeam; ++i) {
        if (checkRobotState(state.robot(t, i), field, config, {})) {
          impossible(*checkRobotState(state.robot(t, i), field, config, robotName(t, i)), "robot.");
        }
      }
    }
  }

  [[noreturn]] void impossible(const std::string& why, std::string_view group) const {
    throw ImpossibleStateError("impossible world state at tick " + std::to_string(state.tick) +
                               " (" + describePhysics(config) + "): " + why + "; " +
                               suspectFields(config, group));
  }
};

namespace {

const SimConfig& simulable(const SimConfig& c) {
  for (const ConfigField& f : configFields()) {
    if (!f.accepts(f.get(c))) {
      throw std::invalid_argument("physics '" + c.profile + "': " + f.key + " = " +
                                  std::to_string(f.get(c)) + " is out of range " + f.range() +
                                  " (" + f.unit + ")");
    }
  }
  if (auto why = checkConfig(c))
    throw std::invalid_argument("physics '" + c.profile + "': " + *why);
  return c;
}

}  // namespace

World::World(const SimConfig& config, const FieldModel& field)
    : impl_(std::make_unique<Impl>(simulable(config), field)) {}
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
  // With a command latency the robots act on the commands of that many ticks ago.
  Commands acting = commands;
  if (!w.delayed.empty()) {
    std::swap(acting, w.delayed[w.delayed_next]);
    w.delayed_next = (w.delayed_next + 1) % w.delayed.size();
  }
  const double h = w.config.dt / w.config.substeps;
  for (int s = 0; s < w.config.substeps; ++s) {
    for (int t = 0; t < kTeams; ++t) {
      for (int i = 0; i < kRobotsPerTeam; ++i) w.driveRobot(t, i, acting[t][i], h);
    }
    w.rollBall(h);
    // With every body asleep a Box2D step changes nothing (stoppages, idle teams): skip it.
    if (w.allAsleep()) continue;
    w.requireBoundedVelocities();
    w.b2->Step(static_cast<float>(h), w.config.velocity_iterations, w.config.position_iterations);
    w.wallSpin();
  }
  ++w.state.tick;
  w.state.time = static_cast<double>(w.state.tick) * w.config.dt;
  w.readState();
  w.requirePossibleState();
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
  impl_->alternateOrder(p);
  impl_->readState();
}

Team World::solvedFirst() const {
  return impl_->solved_first;
}
void World::solveFirst(Team t) {
  impl_->solveFirst(t);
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
