// Textures as description packages ship them: JPEG, PNG, BMP, TGA files and images embedded in
// the mesh file, drawn in a real OSMesa context and checked by pixel; a bad one is a warning.
#include <gtest/gtest.h>
#include <stb_image_write.h>

#include <cstring>
#include <fstream>

#include "core/model/mesh.h"
#include "core/scene/scene.h"
#include "render/gl_renderer.h"
#include "render/osmesa_context.h"
#include "render/png_file.h"
#include "test_util.h"

namespace glissade::render {
namespace {

const Eigen::Vector3i kRed(255, 0, 0), kBlue(0, 0, 255);

// 16 x 16 (whole JPEG blocks): red on the left half or the top half, blue elsewhere.
Image twoColours(bool top_bottom) {
  Image im;
  im.width = im.height = 16;
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x) {
      const bool red = top_bottom ? y < 8 : x < 8;
      im.rgba.insert(im.rgba.end(),
                     {std::uint8_t(red ? 255 : 0), 0, std::uint8_t(red ? 0 : 255), 255});
    }
  return im;
}

std::string writeImage(const std::string& path, const Image& im) {
  const std::string ext = path.substr(path.rfind('.') + 1);
  const void* px = im.rgba.data();
  int ok = 0;
  if (ext == "jpg") ok = stbi_write_jpg(path.c_str(), im.width, im.height, 4, px, 95);
  if (ext == "bmp") ok = stbi_write_bmp(path.c_str(), im.width, im.height, 4, px);
  if (ext == "tga") ok = stbi_write_tga(path.c_str(), im.width, im.height, 4, px);
  if (ext == "png") {
    writePng(path, im.width, im.height, im.rgba);
    ok = 1;
  }
  EXPECT_TRUE(ok) << path;
  return path;
}

Eigen::Vector3i pixel(const Image& im, int x, int y) {
  const size_t i = (static_cast<size_t>(y) * im.width + x) * 4;
  return {im.rgba[i], im.rgba[i + 1], im.rgba[i + 2]};
}

// A 2 x 2 m quad in z = 0 facing +z whose material names `texture` (colour Kd where untextured).
std::string texturedQuad(const std::string& dir, const std::string& texture,
                         const std::string& kd = "1 1 1") {
  test::writeFile(dir + "/quad.mtl", "newmtl m\nKd " + kd + "\nmap_Kd " + texture + "\n");
  return test::writeFile(dir + "/quad.obj",
                         "mtllib quad.mtl\nv -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nvt 0 0\nvt 1 0\n"
                         "vt 1 1\nvt 0 1\nvn 0 0 1\nusemtl m\nf 1/1/1 2/2/1 3/3/1\nf 1/1/1 3/3/1 "
                         "4/4/1\n");
}

// The list drawn looking straight down at `target` from `height` above, y up the image.
Image fromAbove(const DrawList& list, const Eigen::Vector3d& target, double height, int w, int h,
                Camera& c) {
  c.eye = target + Eigen::Vector3d(0, 0, height);
  c.target = target;
  c.up = {0, 1, 0};
  OsmesaContext context;
  GlRenderer renderer(context.procAddress());
  Image im;
  im.width = w;
  im.height = h;
  im.rgba = renderer.image(list, c, w, h);
  return im;
}

// The mesh drawn from 3 m above; the pixels at x = -0.5 and 0.5 (or y = 0.5 and -0.5).
struct Drawn {
  DrawList list;
  Eigen::Vector3i first, second;
};

Drawn draw(const std::string& mesh_file, bool top_bottom = false) {
  model::Geometry g;
  g.shape = model::Geometry::Shape::Mesh;
  g.mesh = model::loadMesh(mesh_file);
  Drawn out;
  addGeometry(out.list, g, Eigen::Isometry3d::Identity());
  Camera c;
  const Image im = fromAbove(out.list, Eigen::Vector3d::Zero(), 3, 320, 240, c);
  auto at = [&](const Eigen::Vector3d& p) {
    const Eigen::Vector3d px = c.project(p, im.width, im.height);
    return pixel(im, static_cast<int>(px.x()), static_cast<int>(px.y()));
  };
  out.first = at(top_bottom ? Eigen::Vector3d(0, 0.5, 0) : Eigen::Vector3d(-0.5, 0, 0));
  out.second = at(top_bottom ? Eigen::Vector3d(0, -0.5, 0) : Eigen::Vector3d(0.5, 0, 0));
  return out;
}

struct WarningLog {
  WarningLog() {
    setWarningHandler([this](const std::string& m) { lines.push_back(m); });
  }
  ~WarningLog() { setWarningHandler(nullptr); }
  std::vector<std::string> lines;
};

TEST(Images, ReadTheFormatsDescriptionPackagesUse) {
  const std::string dir = test::tempDir("image_formats");
  for (const std::string ext : {"png", "jpg", "bmp", "tga"}) {
    const Image im = readImage(writeImage(dir + "/t." + ext, twoColours(false)));
    ASSERT_EQ(im.width, 16) << ext;
    ASSERT_EQ(im.height, 16) << ext;
    const int tol = ext == "jpg" ? 24 : 0;
    EXPECT_LE((pixel(im, 2, 5) - kRed).cwiseAbs().maxCoeff(), tol) << ext;
    EXPECT_LE((pixel(im, 13, 9) - kBlue).cwiseAbs().maxCoeff(), tol) << ext;
  }
}

TEST(Images, AnUnreadableFileIsNamedWithWhatWasExpected) {
  const std::string dir = test::tempDir("image_bad");
  try {
    readImage(test::writeFile(dir + "/bad.jpg", "not an image"));
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("bad.jpg: cannot read as an image"), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("expected JPEG, PNG"), std::string::npos) << e.what();
  }
  EXPECT_THROW(readImage(dir + "/none.png"), std::runtime_error);
}

TEST(Images, AHeaderClaimingAHugeImageIsRefusedBeforeDecoding) {
  // A PNG signature, an IHDR chunk for a 17000 x 100 RGBA image, wider than any GL texture, and
  // an empty IDAT: no pixels.
  std::vector<std::uint8_t> png = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n', 0,    0,
                                   0,    13,  'I', 'H', 'D',  'R',  0,    0,    0x42, 0x68,
                                   0,    0,   0,   100, 8,    6,    0,    0,    0};
  std::uint32_t crc = 0xFFFFFFFFu;  // PNG's CRC-32 over the chunk type and data
  for (size_t i = 12; i < png.size(); ++i) {
    crc ^= png[i];
    for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
  }
  crc ^= 0xFFFFFFFFu;
  for (int k = 3; k >= 0; --k) png.push_back(static_cast<std::uint8_t>(crc >> (8 * k)));
  png.insert(png.end(), {0, 0, 0, 0, 'I', 'D', 'A', 'T', 0x35, 0xAF, 0x06, 0x1E});  // empty IDAT
  try {
    decodeImage(png.data(), png.size(), "huge.png");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("huge.png: a 17000x100 image; expected at most 16384"),
              std::string::npos)
        << e.what();
  }
}

TEST(GlRenderer, DrawsMeshesWithPngAndJpegTextures) {
  for (const std::string ext : {"png", "jpg"}) {
    const std::string dir = test::tempDir("render_texture_" + ext);
    writeImage(dir + "/tex." + ext, twoColours(false));
    const Drawn d = draw(texturedQuad(dir, "tex." + ext));
    ASSERT_TRUE(d.list.meshes.front().texture) << ext;
    EXPECT_LE((d.first - kRed).cwiseAbs().maxCoeff(), 30) << ext << ": " << d.first.transpose();
    EXPECT_LE((d.second - kBlue).cwiseAbs().maxCoeff(), 30) << ext << ": " << d.second.transpose();
  }
}

TEST(GlRenderer, AMissingTextureWarnsOnceAndTheMaterialColourShows) {
  const std::string dir = test::tempDir("render_texture_missing");
  const std::string quad = texturedQuad(dir, "gone.jpg", "0.1 0.8 0.1");
  WarningLog log;
  const Drawn d = draw(quad);
  draw(quad);  // a second frame: no second warning
  ASSERT_EQ(log.lines.size(), 1u);
  EXPECT_NE(log.lines[0].find("gone.jpg: texture file not found"), std::string::npos)
      << log.lines[0];
  EXPECT_NE(log.lines[0].find("quad.obj is drawn in its material colour"), std::string::npos)
      << log.lines[0];
  EXPECT_FALSE(d.list.meshes.front().texture);
  // Green, lit: more green than red or blue on both halves.
  for (const Eigen::Vector3i& px : {d.first, d.second}) {
    EXPECT_GT(px.y(), 100) << px.transpose();
    EXPECT_GT(px.y(), px.x() + 60) << px.transpose();
    EXPECT_GT(px.y(), px.z() + 60) << px.transpose();
  }
}

// glTF binary with the PNG inside it: a quad, red on the image's top half.
std::string glbQuad(const std::string& path, const std::vector<std::uint8_t>& png) {
  const float pos[] = {-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0};
  const float uv[] = {0, 1, 1, 1, 1, 0, 0, 0};  // glTF: v = 0 is the image's top row
  const std::uint16_t idx[] = {0, 1, 2, 0, 2, 3};
  std::vector<std::uint8_t> bin(sizeof pos + sizeof uv + sizeof idx);
  std::memcpy(bin.data(), pos, sizeof pos);
  std::memcpy(bin.data() + sizeof pos, uv, sizeof uv);
  std::memcpy(bin.data() + sizeof pos + sizeof uv, idx, sizeof idx);
  while (bin.size() % 4) bin.push_back(0);
  const size_t image_at = bin.size();
  bin.insert(bin.end(), png.begin(), png.end());
  while (bin.size() % 4) bin.push_back(0);
  std::string json =
      R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],)"
      R"("meshes":[{"primitives":[{"attributes":{"POSITION":0,"TEXCOORD_0":1},"indices":2,"material":0}]}],)"
      R"("materials":[{"pbrMetallicRoughness":{"baseColorTexture":{"index":0}}}],)"
      R"("textures":[{"source":0}],"images":[{"bufferView":3,"mimeType":"image/png"}],)"
      R"("accessors":[{"bufferView":0,"componentType":5126,"count":4,"type":"VEC3","min":[-1,-1,0],"max":[1,1,0]},)"
      R"({"bufferView":1,"componentType":5126,"count":4,"type":"VEC2"},)"
      R"({"bufferView":2,"componentType":5123,"count":6,"type":"SCALAR"}],)"
      R"("bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":48},{"buffer":0,"byteOffset":48,"byteLength":32},)"
      R"({"buffer":0,"byteOffset":80,"byteLength":12},{"buffer":0,"byteOffset":)" +
      std::to_string(image_at) + R"(,"byteLength":)" + std::to_string(png.size()) +
      R"(}],"buffers":[{"byteLength":)" + std::to_string(bin.size()) + "}]}";
  while (json.size() % 4) json += ' ';
  auto u32 = [](std::ofstream& o, std::uint32_t v) { o.write(reinterpret_cast<char*>(&v), 4); };
  std::ofstream o(path, std::ios::binary);
  u32(o, 0x46546C67);  // "glTF"
  u32(o, 2);
  u32(o, static_cast<std::uint32_t>(12 + 8 + json.size() + 8 + bin.size()));
  u32(o, static_cast<std::uint32_t>(json.size()));
  u32(o, 0x4E4F534A);  // JSON
  o.write(json.data(), static_cast<std::streamsize>(json.size()));
  u32(o, static_cast<std::uint32_t>(bin.size()));
  u32(o, 0x004E4942);  // BIN
  o.write(reinterpret_cast<const char*>(bin.data()), static_cast<std::streamsize>(bin.size()));
  return path;
}

TEST(GlRenderer, DrawsATextureEmbeddedInTheMeshFile) {
  const std::string dir = test::tempDir("render_texture_embedded");
  writeImage(dir + "/tex.png", twoColours(true));
  std::ifstream in(dir + "/tex.png", std::ios::binary);
  const std::vector<std::uint8_t> png((std::istreambuf_iterator<char>(in)), {});
  std::filesystem::remove(dir + "/tex.png");  // only the copy inside the mesh file is left
  const Drawn d = draw(glbQuad(dir + "/quad.glb", png), /*top_bottom=*/true);
  ASSERT_TRUE(d.list.meshes.front().mesh->embedded_texture);
  ASSERT_TRUE(d.list.meshes.front().texture);
  EXPECT_LE((d.first - kRed).cwiseAbs().maxCoeff(), 30) << d.first.transpose();
  EXPECT_LE((d.second - kBlue).cwiseAbs().maxCoeff(), 30) << d.second.transpose();
}

// The generated building's floor: a Y_UP-tagged COLLADA quad with a JPEG of alternating light
// and dark tiles, four a metre. Seen from above, two points a quarter metre apart show the two
// tiles the texture puts there; the lamps' missing texture is one warning, the lamps drawn.
TEST(GlRenderer, DrawsTheBuildingsJpegFloorAndWarnsOfItsMissingTexture) {
  WarningLog log;
  const scene::Scene s = scene::loadScene(test::sourcePath("scenes/building.yaml"));
  DrawList list;
  addEnvironment(list, s);
  EXPECT_GT(list.meshes.size(), 100u);
  ASSERT_EQ(log.lines.size(), 1u);
  EXPECT_NE(log.lines[0].find("lamp_shade.jpg: texture file not found"), std::string::npos);
  Camera c;
  const Image im = fromAbove(list, {2.7, 2.6, 0}, 6, 400, 400, c);
  // Tile brightness at a floor point (u, v = world x, y in metres, one texture a metre; image
  // rows from the top, v upward): light tiles where the 32-texel tile indices sum to odd.
  auto light = [](double x, double y) {
    const int tx = static_cast<int>((x - std::floor(x)) * 128) / 32;
    const int ty = static_cast<int>((1 - (y - std::floor(y))) * 128) / 32;
    return (tx + ty) % 2 == 1;
  };
  auto brightness = [&](double x, double y) {
    const Eigen::Vector3d px = c.project({x, y, 0.001}, im.width, im.height);
    return pixel(im, static_cast<int>(px.x()), static_cast<int>(px.y())).sum();
  };
  const Eigen::Vector2d a(2.6, 2.6), b(2.85, 2.6);  // tile centres of neighbouring tiles
  ASSERT_NE(light(a.x(), a.y()), light(b.x(), b.y()));
  const int da = brightness(a.x(), a.y()), db = brightness(b.x(), b.y());
  EXPECT_GT(light(a.x(), a.y()) ? da - db : db - da, 30) << da << " " << db;
}

}  // namespace
}  // namespace glissade::render
