// The rooms the synthetic dataset renders. The living room is built around the ICL-NUIM
// living-room-2 trajectory (camera x in [-1.02, 0.86], y in [-0.39, 0.01], z in [-2.27, 0.41];
// y points down): furniture stands along the walls, low objects fill the middle, so the camera
// stays more than 0.5 m from every surface while each view contains structure at several depths.
// The office is a second, larger layout for the generated camera paths (camera_paths.cpp), which
// keep clear of what stands along its walls (docs/synthetic.md).
#include <cmath>

#include "io/synthetic/scene_impl.hpp"

namespace hf::io::synth {
namespace {

constexpr float kFloorY = 1.3f;     // world y of the floor (y points down)
constexpr float kCeilingY = -1.5f;  // world y of the ceiling
constexpr float kWallX = 2.6f;      // side walls at x = -+kWallX
constexpr float kBackZ = -3.0f;     // wall behind the camera's start
constexpr float kFrontZ = 1.6f;     // wall the camera first looks at (3.85 m: inside a 4 m raycast)

/// World y of a height above the floor.
float up(float h) { return kFloorY - h; }

Eigen::Matrix3f rotation(float yaw_deg, float pitch_deg = 0.0f, float roll_deg = 0.0f) {
  const float k = static_cast<float>(M_PI) / 180.0f;
  return (Eigen::AngleAxisf(yaw_deg * k, Eigen::Vector3f::UnitY()) *
          Eigen::AngleAxisf(pitch_deg * k, Eigen::Vector3f::UnitX()) *
          Eigen::AngleAxisf(roll_deg * k, Eigen::Vector3f::UnitZ()))
      .toRotationMatrix();
}

/// Adds primitives to the scene, optionally in a group frame (an object's own position and yaw)
/// so chairs and tables can be written in their own coordinates and then turned.
class Builder {
 public:
  explicit Builder(SyntheticScene::Impl& s) : s_(s) {}

  /// Starts a new object; the following primitives belong to it, placed by (origin, yaw).
  void object(const char* name, Eigen::Vector3f origin = Eigen::Vector3f::Zero(), float yaw_deg = 0.0f) {
    s_.objects.emplace_back(name);
    origin_ = origin;
    frame_ = rotation(yaw_deg);
  }
  /// Box with full extents `size` centred at `c` (group frame), turned by (yaw, pitch, roll).
  void box(Eigen::Vector3f c, Eigen::Vector3f size, float yaw = 0, float pitch = 0, float roll = 0) {
    add(Shape::box, c, 0.5f * size, rotation(yaw, pitch, roll));
  }
  /// Box spanning heights [h0, h1] above the floor, x in [x0, x1], z in [z0, z1] (group frame).
  void slab(float x0, float x1, float h0, float h1, float z0, float z1) {
    box({0.5f * (x0 + x1), up(0.5f * (h0 + h1)), 0.5f * (z0 + z1)}, {x1 - x0, h1 - h0, z1 - z0});
  }
  /// Vertical cylinder of radius r standing between heights h0 and h1 at (x, z).
  void post(float x, float z, float r, float h0, float h1) {
    add(Shape::cylinder, {x, up(0.5f * (h0 + h1)), z}, {r, 0.5f * (h1 - h0), r}, Eigen::Matrix3f::Identity());
  }
  /// Cylinder with its axis along rot's y.
  void cylinder(Eigen::Vector3f c, float r, float length, const Eigen::Matrix3f& rot) {
    add(Shape::cylinder, c, {r, 0.5f * length, r}, rot);
  }
  void sphere(Eigen::Vector3f c, float r) { add(Shape::sphere, c, {r, r, r}, Eigen::Matrix3f::Identity()); }
  void recess(Eigen::Vector3f lo, Eigen::Vector3f hi) { s_.room.recesses.push_back({lo, hi}); }

 private:
  void add(Shape shape, Eigen::Vector3f c, Eigen::Vector3f half, const Eigen::Matrix3f& rot) {
    Primitive p;
    p.shape = shape;
    p.rot = frame_ * rot;
    p.centre = origin_ + frame_ * c;
    p.half = half;
    p.object = static_cast<int>(s_.objects.size()) - 1;
    s_.prims.push_back(p);
  }

  SyntheticScene::Impl& s_;
  Eigen::Vector3f origin_ = Eigen::Vector3f::Zero();
  Eigen::Matrix3f frame_ = Eigen::Matrix3f::Identity();
};

/// A picture on a wall: a thin canvas and four protruding frame bars. `normal_axis` is the
/// wall's axis (0: x, 2: z), `wall` its coordinate, `inward` +-1 the direction into the room;
/// (a0, a1) the extent along the other horizontal axis, (h0, h1) the heights.
void picture(Builder& b, int normal_axis, float wall, float inward, float a0, float a1, float h0, float h1) {
  const float bar = 0.05f, depth = 0.04f, canvas = 0.015f;
  auto put = [&](float s0, float s1, float g0, float g1, float d) {
    const float n0 = wall, n1 = wall + inward * d;
    if (normal_axis == 0) {
      b.slab(std::min(n0, n1), std::max(n0, n1), g0, g1, s0, s1);
    } else {
      b.slab(s0, s1, g0, g1, std::min(n0, n1), std::max(n0, n1));
    }
  };
  put(a0 + bar, a1 - bar, h0 + bar, h1 - bar, canvas);
  put(a0, a1, h0, h0 + bar, depth);
  put(a0, a1, h1 - bar, h1, depth);
  put(a0, a0 + bar, h0 + bar, h1 - bar, depth);
  put(a1 - bar, a1, h0 + bar, h1 - bar, depth);
}

/// A chair in its own frame: the sitter faces local +z, the backrest is at local -z.
void chair(Builder& b) {
  const float s = 0.44f, leg = 0.035f, seat_h = 0.45f;
  b.slab(-s / 2, s / 2, seat_h - 0.04f, seat_h, -s / 2, s / 2);
  for (float x : {-1.0f, 1.0f}) {
    for (float z : {-1.0f, 1.0f}) {
      const float cx = x * (s / 2 - leg / 2), cz = z * (s / 2 - leg / 2);
      b.slab(cx - leg / 2, cx + leg / 2, 0.0f, seat_h - 0.04f, cz - leg / 2, cz + leg / 2);
    }
    const float cx = x * (s / 2 - leg / 2), cz = -(s / 2 - leg / 2);
    b.slab(cx - leg / 2, cx + leg / 2, seat_h, 0.95f, cz - leg / 2, cz + leg / 2);
  }
  // Backrest board leaning back by 8 degrees.
  b.box({0.0f, up(0.84f), -(s / 2 - leg / 2) - 0.01f}, {s, 0.18f, 0.025f}, 0.0f, -8.0f);
}

/// An office chair in its own frame (the sitter faces local +z): a five-legged base as a disc, a
/// gas column, the seat and a backrest on a bar.
void office_chair(Builder& b) {
  b.post(0, 0, 0.3f, 0.03f, 0.07f);
  b.post(0, 0, 0.03f, 0.07f, 0.45f);
  b.slab(-0.24f, 0.24f, 0.45f, 0.52f, -0.23f, 0.23f);
  b.slab(-0.03f, 0.03f, 0.52f, 0.62f, -0.27f, -0.21f);
  b.box({0.0f, up(0.85f), -0.25f}, {0.44f, 0.45f, 0.05f}, 0.0f, -6.0f);
}

/// A desk in its own frame, the user's side at local +z: top, two panel legs, a modesty panel and
/// a monitor on a stand at the back edge.
void desk(Builder& b) {
  const float hx = 0.7f, hz = 0.35f, top = 0.75f;
  b.slab(-hx, hx, top - 0.03f, top, -hz, hz);
  for (float x : {-hx + 0.015f, hx - 0.015f}) b.slab(x - 0.015f, x + 0.015f, 0.0f, top - 0.03f, -hz + 0.03f, hz - 0.03f);
  b.slab(-hx + 0.03f, hx - 0.03f, 0.3f, top - 0.03f, -hz + 0.02f, -hz + 0.04f);
  b.slab(-0.12f, 0.12f, top, top + 0.015f, -hz + 0.05f, -hz + 0.2f);
  b.post(0.0f, -hz + 0.12f, 0.02f, top + 0.015f, top + 0.2f);
  b.box({0.0f, up(top + 0.34f), -hz + 0.1f}, {0.56f, 0.34f, 0.025f}, 0.0f, -4.0f);
  b.slab(-0.22f, 0.22f, top, top + 0.02f, 0.02f, 0.17f);  // keyboard
}

}  // namespace

void build_office(SyntheticScene::Impl& s) {
  constexpr float kX = 3.3f, kBack = -2.5f, kFront = 2.7f, kCeiling = kFloorY - 2.75f;
  s.room.lo = {-kX, kCeiling, kBack};
  s.room.hi = {kX, kFloorY, kFront};
  Builder b(s);
  b.object("room (floor, ceiling, walls)");

  // Left wall: two window recesses with sills, a radiator under each.
  for (float z0 : {-1.9f, 0.5f}) {
    b.object("window");
    b.recess({-kX - 0.25f, up(2.2f), z0}, {-kX + 0.01f, up(0.9f), z0 + 1.2f});
    b.slab(-kX - 0.25f, -kX + 0.1f, 0.86f, 0.9f, z0 - 0.05f, z0 + 1.25f);
    b.slab(-kX - 0.25f, -kX - 0.2f, 0.9f, 2.2f, z0 + 0.58f, z0 + 0.62f);
    b.object("radiator");
    b.slab(-kX, -kX + 0.1f, 0.2f, 0.7f, z0 + 0.1f, z0 + 1.1f);
  }

  b.object("door");
  b.recess({1.9f, up(2.1f), kFront - 0.01f}, {2.85f, kFloorY, kFront + 0.12f});
  b.slab(1.82f, 1.9f, 0.0f, 2.18f, kFront - 0.02f, kFront);
  b.slab(2.85f, 2.93f, 0.0f, 2.18f, kFront - 0.02f, kFront);
  b.slab(1.82f, 2.93f, 2.1f, 2.18f, kFront - 0.02f, kFront);

  // Right wall: a cork board, a framed whiteboard with a marker tray, a bookcase.
  b.object("notice board");
  b.slab(kX - 0.015f, kX, 1.0f, 1.6f, -2.3f, -1.8f);
  b.object("whiteboard");
  b.slab(kX - 0.012f, kX, 0.95f, 2.05f, -1.55f, 0.35f);
  b.slab(kX - 0.03f, kX, 0.9f, 0.95f, -1.6f, 0.4f);
  b.slab(kX - 0.03f, kX, 2.05f, 2.1f, -1.6f, 0.4f);
  b.slab(kX - 0.03f, kX, 0.95f, 2.05f, -1.6f, -1.55f);
  b.slab(kX - 0.03f, kX, 0.95f, 2.05f, 0.35f, 0.4f);
  b.slab(kX - 0.08f, kX - 0.03f, 0.92f, 0.95f, -0.9f, -0.2f);
  b.object("bookcase");
  const float bx0 = kX - 0.35f, bz0 = 0.8f, bz1 = 2.2f;
  b.slab(bx0, kX, 0.0f, 2.0f, bz0, bz0 + 0.02f);
  b.slab(bx0, kX, 0.0f, 2.0f, bz1 - 0.02f, bz1);
  b.slab(bx0, kX, 1.98f, 2.0f, bz0, bz1);
  for (float h : {0.08f, 0.45f, 0.85f, 1.25f, 1.62f}) b.slab(bx0, kX, h - 0.02f, h, bz0, bz1);
  // Binders and boxes: (shelf height, z centre, width, height, tilt about x).
  const float items[][5] = {{0.45f, 0.95f, 0.08f, 0.3f, 0},  {0.45f, 1.05f, 0.08f, 0.3f, 0},
                            {0.45f, 1.3f, 0.3f, 0.25f, 0},   {0.85f, 1.9f, 0.08f, 0.32f, 12.0f},
                            {0.85f, 2.0f, 0.08f, 0.32f, 0},  {1.25f, 1.1f, 0.4f, 0.2f, 0},
                            {1.62f, 1.6f, 0.08f, 0.28f, 0},  {1.62f, 1.7f, 0.08f, 0.28f, -10.0f}};
  for (const auto& k : items) b.box({kX - 0.16f, up(k[0] + 0.5f * k[3]), k[1]}, {0.26f, k[3], k[2]}, 0.0f, k[4]);

  // Back wall: low filing cabinets with a printer, a kitchenette with upper cabinets.
  b.object("filing cabinets");
  b.slab(-3.0f, -2.5f, 0.0f, 1.0f, kBack, kBack + 0.45f);
  b.slab(-2.45f, -1.95f, 0.0f, 0.72f, kBack, kBack + 0.45f);
  b.slab(-1.9f, -1.4f, 0.0f, 1.0f, kBack, kBack + 0.45f);
  b.box({-2.2f, up(0.9f), kBack + 0.25f}, {0.45f, 0.36f, 0.38f}, 8.0f);
  b.object("kitchenette");
  b.slab(-0.9f, 1.1f, 0.1f, 0.9f, kBack, kBack + 0.6f);
  b.slab(-0.9f, 1.1f, 0.0f, 0.1f, kBack, kBack + 0.52f);
  b.slab(-0.9f, 1.1f, 1.5f, 2.2f, kBack, kBack + 0.35f);
  b.box({0.6f, up(1.05f), kBack + 0.25f}, {0.5f, 0.3f, 0.36f});
  b.post(-0.4f, kBack + 0.3f, 0.08f, 0.9f, 1.15f);

  b.object("column");
  b.slab(0.975f, 1.425f, 0.0f, 2.75f, 0.375f, 0.825f);

  // Two desks back to back in the middle, monitors facing their users, chairs pulled up; a round
  // meeting table towards the front.
  b.object("desk (back)", {-0.4f, 0.0f, -0.35f}, 180.0f);
  desk(b);
  b.object("desk (front)", {-0.4f, 0.0f, 0.35f});
  desk(b);
  b.object("chair (back)", {-0.3f, 0.0f, -1.05f}, 10.0f);
  office_chair(b);
  b.object("chair (front)", {-0.5f, 0.0f, 1.05f}, 190.0f);
  office_chair(b);
  b.object("meeting table", {-0.2f, 0.0f, 1.95f});
  b.post(0, 0, 0.25f, 0.0f, 0.03f);
  b.post(0, 0, 0.04f, 0.03f, 0.7f);
  b.post(0, 0, 0.5f, 0.7f, 0.73f);
  b.object("chair (meeting)", {0.45f, 0.0f, 2.25f}, -120.0f);
  office_chair(b);
  b.object("waste bin");
  b.post(0.55f, -1.3f, 0.15f, 0.0f, 0.35f);

  b.object("lounge bench");
  b.slab(-3.2f, -1.8f, 0.0f, 0.42f, kFront - 0.6f, kFront);
  b.slab(-3.2f, -1.8f, 0.42f, 0.85f, kFront - 0.15f, kFront);
  b.object("potted plant");
  b.post(-1.4f, kFront - 0.35f, 0.18f, 0.0f, 0.4f);
  b.sphere({-1.4f, up(0.75f), kFront - 0.35f}, 0.3f);
  b.sphere({-1.5f, up(1.08f), kFront - 0.3f}, 0.18f);

  b.object("ceiling lights");
  for (float z : {-0.6f, 1.2f}) b.slab(-1.0f, 0.2f, 2.69f, 2.75f, z - 0.15f, z + 0.15f);
  b.object("ceiling duct");
  b.slab(-kX, kX, 2.45f, 2.75f, 2.0f, 2.4f);
}

void build_living_room(SyntheticScene::Impl& s) {
  s.room.lo = {-kWallX, kCeilingY, kBackZ};
  s.room.hi = {kWallX, kFloorY, kFrontZ};
  Builder b(s);
  b.object("room (floor, ceiling, walls)");

  // Door recess in the back wall, with trim and a knob.
  b.object("door");
  b.recess({1.0f, up(2.05f), kBackZ - 0.12f}, {1.9f, kFloorY, kBackZ + 0.01f});
  b.slab(0.92f, 1.0f, 0.0f, 2.13f, kBackZ, kBackZ + 0.02f);
  b.slab(1.9f, 1.98f, 0.0f, 2.13f, kBackZ, kBackZ + 0.02f);
  b.slab(0.92f, 1.98f, 2.05f, 2.13f, kBackZ, kBackZ + 0.02f);
  b.cylinder({1.8f, up(1.0f), kBackZ - 0.095f}, 0.01f, 0.05f, rotation(0, 90));
  b.sphere({1.8f, up(1.0f), kBackZ - 0.06f}, 0.03f);

  // Window recess in the left wall with a sill and a mullion.
  b.object("window");
  b.recess({-kWallX - 0.2f, up(2.1f), -2.4f}, {-kWallX + 0.01f, up(0.9f), -1.5f});
  b.slab(-kWallX - 0.2f, -kWallX + 0.12f, 0.87f, 0.92f, -2.46f, -1.44f);
  b.slab(-kWallX - 0.2f, -kWallX - 0.14f, 0.9f, 2.1f, -1.97f, -1.93f);

  b.object("sofa");
  b.slab(-kWallX, -1.75f, 0.0f, 0.40f, -0.82f, 0.82f);
  b.slab(-2.35f, -1.77f, 0.40f, 0.50f, -0.80f, -0.01f);
  b.slab(-2.35f, -1.77f, 0.40f, 0.50f, 0.01f, 0.80f);
  b.slab(-kWallX, -2.35f, 0.0f, 0.85f, -0.82f, 0.82f);
  b.slab(-kWallX, -1.75f, 0.0f, 0.62f, -1.0f, -0.82f);
  b.slab(-kWallX, -1.75f, 0.0f, 0.62f, 0.82f, 1.0f);

  b.object("coffee table", {-1.25f, 0.0f, -0.05f}, 10.0f);
  b.slab(-0.275f, 0.275f, 0.41f, 0.45f, -0.5f, 0.5f);
  b.slab(-0.25f, 0.25f, 0.12f, 0.14f, -0.45f, 0.45f);
  for (float x : {-0.23f, 0.23f})
    for (float z : {-0.45f, 0.45f}) b.post(x, z, 0.02f, 0.0f, 0.41f);

  b.object("round side table", {-2.2f, 0.0f, 1.28f});
  b.post(0, 0, 0.18f, 0.0f, 0.03f);
  b.post(0, 0, 0.03f, 0.03f, 0.55f);
  b.post(0, 0, 0.28f, 0.55f, 0.58f);
  b.sphere({0.05f, up(0.66f), 0.02f}, 0.08f);

  b.object("floor lamp", {-1.55f, 0.0f, 1.32f});
  b.post(0, 0, 0.16f, 0.0f, 0.03f);
  b.post(0, 0, 0.015f, 0.03f, 1.55f);
  b.sphere({0, up(1.7f), 0}, 0.2f);

  b.object("wall shelf");
  b.slab(-kWallX, -2.35f, 1.55f, 1.575f, 0.6f, 1.5f);
  b.slab(-kWallX, -2.35f, 1.95f, 1.975f, 0.6f, 1.5f);
  b.slab(-kWallX, -2.4f, 1.575f, 1.8f, 0.7f, 0.85f);
  b.box({-2.5f, up(1.7f), 1.1f}, {0.16f, 0.25f, 0.2f}, 30.0f);
  b.sphere({-2.47f, up(2.075f), 1.25f}, 0.1f);

  b.object("picture above the sofa");
  picture(b, 0, -kWallX, 1.0f, -0.7f, 0.3f, 1.25f, 1.85f);
  b.object("picture on the right wall");
  picture(b, 0, kWallX, -1.0f, 0.35f, 1.2f, 1.3f, 1.9f);
  b.object("picture on the back wall");
  picture(b, 2, kBackZ, 1.0f, -2.1f, -1.2f, 1.2f, 1.8f);

  b.object("TV cabinet");
  b.slab(-1.1f, 0.5f, 0.1f, 0.5f, kFrontZ - 0.4f, kFrontZ);
  for (float x : {-1.05f, 0.45f})
    for (float z : {kFrontZ - 0.35f, kFrontZ - 0.05f}) b.post(x, z, 0.025f, 0.0f, 0.1f);
  b.slab(-0.6f, 0.0f, 0.5f, 0.58f, kFrontZ - 0.3f, kFrontZ - 0.2f);

  b.object("TV");
  b.slab(-0.9f, 0.3f, 0.85f, 1.55f, kFrontZ - 0.06f, kFrontZ);

  b.object("front wall panels");
  for (float x0 : {0.85f, 1.4f, 1.95f}) b.slab(x0, x0 + 0.5f, 0.15f, 0.95f, kFrontZ - 0.015f, kFrontZ);

  b.object("dining table", {1.45f, 0.0f, 0.75f});
  b.slab(-0.4f, 0.4f, 0.71f, 0.75f, -0.6f, 0.6f);
  for (float x : {-0.34f, 0.34f})
    for (float z : {-0.52f, 0.52f}) b.post(x, z, 0.025f, 0.0f, 0.71f);

  b.object("chair (east, front)", {2.1f, 0.0f, 0.45f}, -80.0f);
  chair(b);
  b.object("chair (east, back)", {2.1f, 0.0f, 1.1f}, -100.0f);
  chair(b);
  b.object("chair (west)", {0.85f, 0.0f, 1.05f}, 105.0f);
  chair(b);

  b.object("bookshelf");
  const float sx0 = 2.26f, sz0 = -1.7f, sz1 = -0.5f;
  b.slab(sx0, kWallX, 0.0f, 2.0f, sz0, sz0 + 0.02f);
  b.slab(sx0, kWallX, 0.0f, 2.0f, sz1 - 0.02f, sz1);
  b.slab(sx0, kWallX, 1.98f, 2.0f, sz0, sz1);
  b.slab(sx0, kWallX, 0.0f, 0.08f, sz0, sz1);
  for (float h : {0.45f, 0.85f, 1.25f, 1.62f}) b.slab(sx0, kWallX, h - 0.02f, h, sz0, sz1);
  // Books: (shelf top height, z centre, thickness, height, tilt about x).
  const float books[][5] = {{0.45f, -1.62f, 0.05f, 0.30f, 0},    {0.45f, -1.56f, 0.04f, 0.26f, 0},
                            {0.45f, -1.51f, 0.06f, 0.32f, 0},    {0.45f, -1.40f, 0.05f, 0.28f, 18.0f},
                            {0.85f, -1.05f, 0.05f, 0.30f, 0},    {0.85f, -0.99f, 0.07f, 0.34f, 0},
                            {0.85f, -0.92f, 0.05f, 0.25f, 0},    {1.25f, -1.3f, 0.30f, 0.06f, 0},
                            {1.31f, -1.28f, 0.25f, 0.05f, 0},    {1.62f, -0.75f, 0.05f, 0.29f, -15.0f}};
  for (const auto& k : books) {
    b.box({2.44f, up(k[0] + 0.5f * k[3]), k[1]}, {0.24f, k[3], k[2]}, 0.0f, k[4]);
  }
  b.box({2.43f, up(1.36f + 0.04f), -1.29f}, {0.2f, 0.08f, 0.2f}, 25.0f);

  b.object("sideboard");
  b.slab(-2.45f, -1.05f, 0.1f, 0.72f, kBackZ, kBackZ + 0.4f);
  b.slab(-2.4f, -1.1f, 0.0f, 0.1f, kBackZ, kBackZ + 0.35f);
  b.post(-1.4f, kBackZ + 0.2f, 0.07f, 0.72f, 1.02f);

  b.object("plank leaning on the back wall");
  const float tilt = std::asin(0.38f / 1.9f);
  b.box({-0.8f, up(0.95f * std::cos(tilt)), kBackZ + 0.95f * std::sin(tilt) + 0.0125f}, {0.3f, 1.9f, 0.025f}, 0.0f,
        tilt * 180.0f / static_cast<float>(M_PI));

  b.object("boxes on the floor");
  b.box({0.35f, up(0.2f), -2.7f}, {0.5f, 0.4f, 0.45f}, 15.0f);
  b.box({0.32f, up(0.54f), -2.68f}, {0.35f, 0.28f, 0.3f}, -20.0f);
  b.box({-0.15f, up(0.125f), -2.75f}, {0.3f, 0.25f, 0.3f}, 40.0f);

  b.object("ball");
  b.sphere({1.0f, up(0.17f), -1.95f}, 0.17f);

  b.object("potted plant");
  b.post(2.25f, -2.65f, 0.2f, 0.0f, 0.45f);
  b.sphere({2.25f, up(0.85f), -2.65f}, 0.32f);
  b.sphere({2.15f, up(1.2f), -2.55f}, 0.2f);

  b.object("ramp");
  b.box({-0.45f, up(0.0f), 0.7f}, {0.5f, 0.12f, 0.7f}, 25.0f, 18.0f);

  b.object("ceiling beam");
  b.slab(-kWallX, kWallX, 2.6f, 2.8f, -0.95f, -0.75f);

  b.object("pendant lamp");
  b.post(1.45f, 0.75f, 0.006f, 2.2f, 2.8f);
  b.sphere({1.45f, up(2.1f), 0.75f}, 0.16f);
}

}  // namespace hf::io::synth
