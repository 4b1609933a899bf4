// The meshes of the 3D view (ui/scene_mesh.*), checked without any 3D API: every triangle is
// wound counter-clockwise seen from the side its normals point to, normals are unit vectors,
// boxes are closed, and the board, the ground and the north marker are where the view expects
// them.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <utility>

#include "ui/scene_mesh.hpp"

using namespace imu::ui::scene;

namespace {

struct Vertex {
    Vec3 p, n;
    float u = 0, v = 0;
};

Vertex vertexAt(const Mesh& m, int i) {
    const float* f = m.data().data() + i * Mesh::kFloatsPerVertex;
    return {{f[0], f[1], f[2]}, {f[3], f[4], f[5]}, f[6], f[7]};
}

Vec3 sub(Vec3 a, Vec3 b) {
    return {a.x - b.x, a.y - b.y, a.z - b.z};
}
Vec3 cross(Vec3 a, Vec3 b) {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
float dot(Vec3 a, Vec3 b) {
    return a.x * b.x + a.y * b.y + a.z * b.z;
}

struct Box3 {
    Vec3 min{1e9f, 1e9f, 1e9f}, max{-1e9f, -1e9f, -1e9f};
};

Box3 bounds(const Mesh& m) {
    Box3 b;
    for (int i = 0; i < m.vertexCount(); ++i) {
        const Vec3 p = vertexAt(m, i).p;
        b.min = {std::min(b.min.x, p.x), std::min(b.min.y, p.y), std::min(b.min.z, p.z)};
        b.max = {std::max(b.max.x, p.x), std::max(b.max.y, p.y), std::max(b.max.z, p.z)};
    }
    return b;
}

// Triangles whose winding disagrees with the normals their vertices carry.
int misWound(const Mesh& m) {
    int bad = 0;
    for (int i = 0; i + 2 < m.vertexCount(); i += 3) {
        const Vertex a = vertexAt(m, i), b = vertexAt(m, i + 1), c = vertexAt(m, i + 2);
        const Vec3 face = cross(sub(b.p, a.p), sub(c.p, a.p));
        if (dot(face, a.n) <= 0 || dot(face, b.n) <= 0 || dot(face, c.n) <= 0) ++bad;
    }
    return bad;
}

void expectWellFormed(const Mesh& m) {
    ASSERT_GT(m.vertexCount(), 0);
    EXPECT_EQ(m.vertexCount() % 3, 0);
    EXPECT_EQ(misWound(m), 0);
    for (int i = 0; i < m.vertexCount(); ++i) {
        const Vertex v = vertexAt(m, i);
        EXPECT_NEAR(std::sqrt(dot(v.n, v.n)), 1.0f, 1e-5f) << "vertex " << i;
        EXPECT_GT(v.u, 0.0f);
        EXPECT_LT(v.u, 1.0f);
        EXPECT_FLOAT_EQ(v.v, 0.5f);
    }
}

}  // namespace

TEST(SceneMesh, ABoxIsTwelveOutwardTrianglesAndClosed) {
    Mesh m;
    m.addBox({2, 1, 0.5f}, {1, 2, 3}, Part::Pcb);
    ASSERT_EQ(m.vertexCount(), 36);
    expectWellFormed(m);
    const Box3 b = bounds(m);
    for (const auto& [got, want] :
         {std::pair{b.min, Vec3{0, 1.5f, 2.75f}}, {b.max, {2, 2.5f, 3.25f}}}) {
        EXPECT_FLOAT_EQ(got.x, want.x);
        EXPECT_FLOAT_EQ(got.y, want.y);
        EXPECT_FLOAT_EQ(got.z, want.z);
    }
    // Closed: the area-weighted face normals cancel, and every normal points away from the centre.
    Vec3 sum;
    for (int i = 0; i < 36; i += 3) {
        const Vertex a = vertexAt(m, i), c1 = vertexAt(m, i + 1), c2 = vertexAt(m, i + 2);
        const Vec3 face = cross(sub(c1.p, a.p), sub(c2.p, a.p));
        sum = {sum.x + face.x, sum.y + face.y, sum.z + face.z};
        EXPECT_GT(dot(a.n, sub(a.p, {1, 2, 3})), 0);
    }
    EXPECT_NEAR(dot(sum, sum), 0, 1e-10);
}

TEST(SceneMesh, AnArrowRunsAlongItsAxisToItsTip) {
    for (const Vec3 axis : {Vec3{1, 0, 0}, Vec3{0, 1, 0}, Vec3{0, 0, -1}}) {
        Mesh m;
        m.addArrow(axis, 1.5f, 0.03f, 0.08f, 0.2f, Part::AxisX);
        expectWellFormed(m);
        float furthest = 0, widest = 0;
        for (int i = 0; i < m.vertexCount(); ++i) {
            const Vec3 p = vertexAt(m, i).p;
            const float along = dot(p, axis);
            const Vec3 off = sub(p, {axis.x * along, axis.y * along, axis.z * along});
            furthest = std::max(furthest, along);
            widest = std::max(widest, std::sqrt(dot(off, off)));
            EXPECT_GE(along, -1e-6f);
        }
        EXPECT_NEAR(furthest, 1.7f, 1e-5f);
        EXPECT_NEAR(widest, 0.08f, 1e-5f);
    }
}

TEST(SceneMesh, TheBoardIsTheGy85WithItsBodyAxes) {
    const Mesh m = boardMesh();
    expectWellFormed(m);
    const Box3 b = bounds(m);
    // FRD: the X arrow ends 1.8 forward, Y 1.5 right, Z 1.2 down; the pins stand up (-z).
    EXPECT_NEAR(b.max.x, 1.8f, 1e-4f);
    EXPECT_NEAR(b.max.y, 1.5f, 1e-4f);
    EXPECT_NEAR(b.max.z, 1.2f, 1e-4f);
    EXPECT_NEAR(b.min.x, -1.1f, 1e-4f);
    EXPECT_NEAR(b.min.y, -0.75f, 1e-4f);
    EXPECT_LT(b.min.z, -0.3f);
    // Every part of the board is drawn in its own colour.
    std::set<float> swatches;
    for (int i = 0; i < m.vertexCount(); ++i) swatches.insert(vertexAt(m, i).u);
    for (const Part p : {Part::Pcb, Part::Chip, Part::ChipGrey, Part::Header, Part::Gold,
                         Part::Silk, Part::AxisX, Part::AxisY, Part::AxisZ})
        EXPECT_EQ(swatches.count(paletteU(p)), 1u) << "part " << int(p);
}

TEST(SceneMesh, TheGroundLiesBelowTheBoardWithTheNorthMarkerAtMinusZ) {
    const Mesh m = groundMesh();
    expectWellFormed(m);
    const Box3 b = bounds(m);
    EXPECT_NEAR(b.min.y, kGroundY, 1e-5f);
    EXPECT_NEAR(b.max.x, 5.0f, 0.02f);
    EXPECT_NEAR(b.min.x, -5.0f, 0.02f);
    // The north marker goes beyond the grid's north edge (scene -z), nothing beyond the south.
    EXPECT_LT(b.min.z, -5.2f);
    EXPECT_NEAR(b.max.z, 5.0f, 0.02f);
    int north = 0;
    for (int i = 0; i < m.vertexCount(); ++i) {
        const Vertex v = vertexAt(m, i);
        if (v.u != paletteU(Part::North)) continue;
        ++north;
        EXPECT_LE(v.p.z, 1e-4f) << "the north marker is north of the board";
    }
    EXPECT_GT(north, 0);
}

TEST(SceneMesh, ThePaletteHasOneDistinctSwatchPerPart) {
    std::set<float> us;
    for (int i = 0; i < int(Part::Count); ++i) us.insert(paletteU(Part(i)));
    EXPECT_EQ(us.size(), std::size_t(Part::Count));
    EXPECT_EQ(palette().size(), std::size_t(Part::Count));
    EXPECT_GT(palette()[std::size_t(Part::Gold)].specular,
              palette()[std::size_t(Part::Pcb)].specular)
        << "gold pins shine, the solder mask does not";
}
