#pragma once
// Triangle meshes for the 3D view, built without any 3D API: each drawn object (the board, the
// ground with its grid and north marker, the reference board) is one mesh, so the renderer
// issues one draw call per object. A software rasteriser pays for every draw call and Qt3D for
// every entity: the board drawn as 24 entities cost about 3 ms a frame on llvmpipe.
//
// Colours come from a palette: every vertex carries the texture coordinate of its swatch in a
// one-row palette texture, so one material paints every part.
#include <array>
#include <cstdint>
#include <vector>

namespace imu::ui::scene {

struct Vec3 {
    float x = 0, y = 0, z = 0;
};

struct Swatch {
    std::uint8_t r = 0, g = 0, b = 0;
    std::uint8_t specular = 40;  // grey level of the specular colour: gold pins shine, the PCB not
};

enum class Part : std::uint8_t {
    Pcb,
    Chip,
    ChipGrey,
    Header,
    Gold,
    Silk,
    AxisX,
    AxisY,
    AxisZ,
    GridMinor,
    GridAxis,
    North,
    Count
};

// The swatch of each Part, in Part order: the palette texture is this row of colours.
const std::array<Swatch, std::size_t(Part::Count)>& palette();

// Texture coordinate u of a part's swatch in the palette row (v is 0.5).
float paletteU(Part part);

// Non-indexed triangles, counter-clockwise seen from outside, 8 floats per vertex:
// position x y z, normal x y z, texture coordinate u v.
class Mesh {
  public:
    static constexpr int kFloatsPerVertex = 8;

    // An axis-aligned box of `size` centred on `at`.
    void addBox(Vec3 size, Vec3 at, Part part);
    // An arrow from the origin along the unit vector `axis`: a cylinder of `length` and a cone
    // of `tipLength` on top.
    void addArrow(Vec3 axis, float length, float shaftRadius, float tipRadius, float tipLength,
                  Part part);
    // A flat strip of `width` from `from` to `to`, facing `facing` (a grid line on the ground,
    // a stroke of a letter).
    void addStroke(Vec3 from, Vec3 to, float width, Vec3 facing, Part part);

    const std::vector<float>& data() const { return data_; }
    int vertexCount() const { return int(data_.size()) / kFloatsPerVertex; }

  private:
    struct Corner {
        Vec3 p, n;  // position and the normal of the surface there
    };
    // Wound counter-clockwise around `outward` whatever order the corners come in.
    void triangle(Corner a, Corner b, Corner c, Vec3 outward, Part part);
    void flatQuad(Vec3 a, Vec3 b, Vec3 c, Vec3 d, Vec3 normal, Part part);  // a b c d in turn
    void vertex(const Corner& c, Part part);

    std::vector<float> data_;
};

// Meshes of the scene. The board is in body FRD coordinates (x forward, y right, z down); the
// ground is in scene coordinates (y up, north -z), lying at kGroundY.
constexpr float kGroundY = -1.3f;
Mesh boardMesh();
Mesh referenceBoardMesh();
Mesh groundMesh();

}  // namespace imu::ui::scene
