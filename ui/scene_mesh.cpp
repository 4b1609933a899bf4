#include "ui/scene_mesh.hpp"

#include <cmath>

namespace imu::ui::scene {
namespace {

constexpr float kPi = 3.14159265358979323846f;
// Facets around an arrow's shaft and tip: round enough at the sizes the view shows them. A
// shaft is a few pixels wide: its facets are long slivers, the most expensive triangles for a
// software rasteriser, so it gets few.
constexpr int kShaftSlices = 6;
constexpr int kTipSlices = 12;

Vec3 operator+(Vec3 a, Vec3 b) {
    return {a.x + b.x, a.y + b.y, a.z + b.z};
}
Vec3 operator-(Vec3 a, Vec3 b) {
    return {a.x - b.x, a.y - b.y, a.z - b.z};
}
Vec3 operator*(Vec3 a, float s) {
    return {a.x * s, a.y * s, a.z * s};
}
float dot(Vec3 a, Vec3 b) {
    return a.x * b.x + a.y * b.y + a.z * b.z;
}
Vec3 cross(Vec3 a, Vec3 b) {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
Vec3 normalized(Vec3 a) {
    const float n = std::sqrt(dot(a, a));
    return n > 0 ? a * (1 / n) : a;
}

// Two unit vectors p, q with p x q = axis.
void perpendiculars(Vec3 axis, Vec3& p, Vec3& q) {
    const Vec3 other = std::abs(axis.x) < 0.9f ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
    p = normalized(cross(other, axis));
    q = cross(axis, p);
}

}  // namespace

const std::array<Swatch, std::size_t(Part::Count)>& palette() {
    static const std::array<Swatch, std::size_t(Part::Count)> swatches = {{
        {20, 120, 45, 25},    // Pcb: solder-mask green, matte
        {28, 28, 32, 60},     // Chip: gyro, magnetometer
        {45, 45, 52, 60},     // ChipGrey: accelerometer, regulator
        {15, 15, 15, 40},     // Header
        {212, 175, 55, 200},  // Gold pins
        {235, 235, 235, 40},  // Silk screen
        {220, 40, 40, 70},    // AxisX: forward, red
        {40, 200, 60, 70},    // AxisY: right, green
        {50, 90, 230, 70},    // AxisZ: down, blue
        {150, 160, 175, 10},  // GridMinor
        {200, 205, 215, 10},  // GridAxis: the east and north lines through the origin
        {240, 170, 30, 60},   // North marker
    }};
    return swatches;
}

float paletteU(Part part) {
    return (float(part) + 0.5f) / float(Part::Count);
}

void Mesh::vertex(const Corner& c, Part part) {
    data_.insert(data_.end(), {c.p.x, c.p.y, c.p.z, c.n.x, c.n.y, c.n.z, paletteU(part), 0.5f});
}

void Mesh::triangle(Corner a, Corner b, Corner c, Vec3 outward, Part part) {
    if (dot(cross(b.p - a.p, c.p - a.p), outward) < 0) std::swap(b, c);
    vertex(a, part);
    vertex(b, part);
    vertex(c, part);
}

void Mesh::flatQuad(Vec3 a, Vec3 b, Vec3 c, Vec3 d, Vec3 normal, Part part) {
    triangle({a, normal}, {b, normal}, {c, normal}, normal, part);
    triangle({a, normal}, {c, normal}, {d, normal}, normal, part);
}

void Mesh::addBox(Vec3 size, Vec3 at, Part part) {
    const Vec3 h = size * 0.5f;
    const Vec3 axes[3] = {{h.x, 0, 0}, {0, h.y, 0}, {0, 0, h.z}};
    for (int k = 0; k < 3; ++k) {
        const Vec3 u = axes[(k + 1) % 3], v = axes[(k + 2) % 3];
        for (const float side : {1.0f, -1.0f}) {
            const Vec3 centre = at + axes[k] * side;
            const Vec3 normal = normalized(axes[k] * side);
            flatQuad(centre - u - v, centre + u - v, centre + u + v, centre - u + v, normal, part);
        }
    }
}

void Mesh::addArrow(Vec3 axis, float length, float shaftRadius, float tipRadius, float tipLength,
                    Part part) {
    axis = normalized(axis);
    Vec3 p, q;
    perpendiculars(axis, p, q);
    const auto radial = [&](int i, int slices) {
        const float a = 2 * kPi * float(i) / float(slices);
        return p * std::cos(a) + q * std::sin(a);
    };
    const Vec3 tipBase = axis * length, apex = axis * (length + tipLength);
    for (int i = 0; i < kShaftSlices; ++i) {
        const Vec3 r0 = radial(i, kShaftSlices), r1 = radial(i + 1, kShaftSlices);
        const Vec3 rMid = normalized(r0 + r1);
        const Corner b0{r0 * shaftRadius, r0}, b1{r1 * shaftRadius, r1};
        const Corner t0{r0 * shaftRadius + tipBase, r0}, t1{r1 * shaftRadius + tipBase, r1};
        triangle(b0, b1, t1, rMid, part);
        triangle(b0, t1, t0, rMid, part);
    }
    // The cone's side normal leans towards the apex by the cone's half angle.
    const auto coneNormal = [&](Vec3 r) { return normalized(r * tipLength + axis * tipRadius); };
    const Vec3 down = axis * -1.0f;
    for (int i = 0; i < kTipSlices; ++i) {
        const Vec3 r0 = radial(i, kTipSlices), r1 = radial(i + 1, kTipSlices);
        const Vec3 rMid = normalized(r0 + r1);
        const Corner c0{tipBase + r0 * tipRadius, coneNormal(r0)};
        const Corner c1{tipBase + r1 * tipRadius, coneNormal(r1)};
        triangle(c0, c1, {apex, coneNormal(rMid)}, coneNormal(rMid), part);
        triangle({tipBase, down}, {c0.p, down}, {c1.p, down}, down, part);
    }
}

void Mesh::addStroke(Vec3 from, Vec3 to, float width, Vec3 facing, Part part) {
    facing = normalized(facing);
    const Vec3 side = normalized(cross(facing, to - from)) * (width / 2);
    flatQuad(from - side, to - side, to + side, from + side, facing, part);
}

Mesh boardMesh() {
    Mesh m;
    const float thickness = 0.06f, top = -thickness / 2;  // FRD: "up" is -z
    m.addBox({2.2f, 1.5f, thickness}, {0, 0, 0}, Part::Pcb);
    // Chips: gyro (ITG-3205), accelerometer (ADXL345), magnetometer (HMC5883L), regulator.
    m.addBox({0.32f, 0.32f, 0.08f}, {0.45f, -0.35f, top - 0.04f}, Part::Chip);
    m.addBox({0.28f, 0.22f, 0.06f}, {0.45f, 0.35f, top - 0.03f}, Part::ChipGrey);
    m.addBox({0.26f, 0.26f, 0.06f}, {-0.15f, 0.0f, top - 0.03f}, Part::Chip);
    m.addBox({0.2f, 0.12f, 0.07f}, {-0.35f, 0.5f, top - 0.035f}, Part::ChipGrey);
    // A black pin header with eight gold pins along the back edge.
    m.addBox({0.12f, 1.3f, 0.14f}, {-0.98f, 0, top - 0.07f}, Part::Header);
    for (int i = 0; i < 8; ++i)
        m.addBox({0.03f, 0.03f, 0.32f}, {-0.98f, -0.56f + float(i) * 0.16f, top - 0.16f},
                 Part::Gold);
    // A white silk-screen bar near the front edge marks the forward direction.
    m.addBox({0.35f, 0.04f, 0.005f}, {0.85f, 0, top - 0.003f}, Part::Silk);
    // Body axes: X red forward, Y green right, Z blue down.
    m.addArrow({1, 0, 0}, 1.6f, 0.025f, 0.07f, 0.2f, Part::AxisX);
    m.addArrow({0, 1, 0}, 1.3f, 0.025f, 0.07f, 0.2f, Part::AxisY);
    m.addArrow({0, 0, 1}, 1.0f, 0.025f, 0.07f, 0.2f, Part::AxisZ);
    return m;
}

Mesh referenceBoardMesh() {
    Mesh m;
    m.addBox({2.24f, 1.54f, 0.08f}, {0, 0, 0}, Part::Pcb);
    m.addArrow({1, 0, 0}, 1.6f, 0.025f, 0.07f, 0.2f, Part::Pcb);
    return m;
}

Mesh groundMesh() {
    Mesh m;
    // One line a metre (a board length is 2.2): each line costs a software rasteriser about as
    // much as the board.
    const float y = kGroundY, half = 5.0f, step = 1.0f;
    const Vec3 up{0, 1, 0};
    for (int i = 0; i <= int(2 * half / step + 0.5f); ++i) {
        const float v = -half + float(i) * step;
        const bool axis = std::abs(v) < 1e-3f;
        // The axis lines sit a hair above the others so that they win where they cross.
        const float w = axis ? 0.025f : 0.01f, lineY = axis ? y + 0.001f : y;
        const Part part = axis ? Part::GridAxis : Part::GridMinor;
        m.addStroke({-half, lineY, v}, {half, lineY, v}, w, up, part);  // along east
        m.addStroke({v, lineY, -half}, {v, lineY, half}, w, up, part);  // along north
    }
    // The north marker: an arrow from the board's centre to the grid's north edge, and an "N"
    // standing beyond the edge, facing south.
    m.addArrow({0, 0, -1}, half - 0.6f, 0.025f, 0.07f, 0.2f, Part::North);
    const float z = -half - 0.3f, bottom = y + 0.06f, top = y + 0.86f, left = -0.28f, right = 0.28f;
    const Vec3 south{0, 0, 1};
    const float stroke = 0.1f;
    m.addStroke({left, bottom, z}, {left, top, z}, stroke, south, Part::North);
    m.addStroke({left, top, z}, {right, bottom, z}, stroke, south, Part::North);
    m.addStroke({right, bottom, z}, {right, top, z}, stroke, south, Part::North);
    return m;
}

}  // namespace imu::ui::scene
