// Our RICHMAP_THERMAL / RICHMAP_CAMERA log lines: lossless round trips, and every kind of
// corruption refused with the field it is in.

#include <catch2/catch.hpp>

#include "drivers/replay/carmen_format.h"
#include "codec/png_codec.h"
#include "drivers/replay/frame_codec.h"
#include "mapping/sensor/jpeg_codec.h"

namespace richmap::carmen {
namespace {

ThermalFrame NoisyFrame() {
  ThermalFrame f;
  f.stamp_seconds = 12.34;
  f.sensor_name = "thermal";
  f.width = 32;
  f.height = 24;
  for (int i = 0; i < 32 * 24; ++i) f.temperature_celsius.push_back(20.0f + 0.37f * (i % 97) - 3.0f * (i % 5));
  f.temperature_celsius[5] = 612.5f;  // a fire
  f.temperature_celsius[6] = -40.0f;
  return f;
}

std::string Replace(std::string line, const std::string& from, const std::string& to) {
  const std::size_t i = line.find(from);
  REQUIRE(i != std::string::npos);
  return line.replace(i, from.size(), to);
}

TEST_CASE("base64 round-trips any bytes and refuses bad text", "[drivers][replay]") {
  for (std::size_t n : {0u, 1u, 2u, 3u, 4u, 5u, 100u, 1001u}) {
    std::vector<std::uint8_t> bytes(n);
    for (std::size_t i = 0; i < n; ++i) bytes[i] = static_cast<std::uint8_t>(i * 37 + 11);
    const StatusOr<std::vector<std::uint8_t>> back = DecodeBase64(EncodeBase64(bytes.data(), n));
    REQUIRE(back.ok());
    CHECK(*back == bytes);
  }
  CHECK_FALSE(DecodeBase64("abc").ok());
  CHECK(DecodeBase64("ab$d").status().message().find("offset 2") != std::string::npos);
  CHECK_FALSE(DecodeBase64("a=bc").ok());
}

TEST_CASE("A thermal frame in C round-trips through its log line to 0.05 K", "[drivers][replay]") {
  const ThermalFrame frame = NoisyFrame();
  const StatusOr<std::string> line = FormatThermal(frame, "host");
  REQUIRE(line.ok());
  CHECK(line->rfind("RICHMAP_THERMAL thermal 32 24 ", 0) == 0);
  const StatusOr<Record> r = ParseLine(*line, {});
  INFO(r.status().message());
  REQUIRE(r.ok());
  const auto& back = std::get<ThermalFrame>(*r);
  CHECK(back.stamp_seconds == Approx(12.34));
  CHECK(back.sensor_name == "thermal");
  REQUIRE(back.width == 32);
  REQUIRE(back.height == 24);
  double worst = 0.0;
  for (int row = 0; row < 24; ++row) {
    for (int col = 0; col < 32; ++col) {
      worst = std::max(worst, static_cast<double>(std::abs(back.TemperatureCelsiusAt(col, row) -
                                                           frame.TemperatureCelsiusAt(col, row))));
    }
  }
  CHECK(worst <= 0.0501);
  // Raw counts go through untouched, with their own scale.
  ThermalFrame raw;
  raw.width = 4;
  raw.height = 2;
  raw.encoding = ThermalFrame::Encoding::kRawCounts;
  raw.raw_counts = {7000, 7001, 7500, 8000, 7000, 65000, 7100, 7200};
  raw.kelvin_per_count = 0.04;
  const StatusOr<Record> raw_back = ParseLine(*FormatThermal(raw, "h"), {});
  REQUIRE(raw_back.ok());
  CHECK(std::get<ThermalFrame>(*raw_back).raw_counts == raw.raw_counts);
  CHECK(std::get<ThermalFrame>(*raw_back).kelvin_per_count == 0.04);
}

TEST_CASE("A non-radiometric camera's 8-bit intensity frame reads through its span", "[drivers][replay]") {
  // Intensity 0..255 over a span its gain and level set, here 0..255 C: 1 K per count from 0 C.
  const std::vector<std::uint8_t> intensity = {0, 20, 100, 255, 60, 61};
  const StatusOr<std::vector<std::uint8_t>> png = codec::EncodePng(3, 2, 1, 8, intensity.data());
  REQUIRE(png.ok());
  const std::string line = "RICHMAP_THERMAL ir8 3 2 1.0 273.15 " + EncodeBase64(png->data(), png->size()) + " 5.0 h 5.0";
  const StatusOr<Record> r = ParseLine(line, {});
  INFO(r.status().message());
  REQUIRE(r.ok());
  const auto& frame = std::get<ThermalFrame>(*r);
  CHECK(frame.raw_counts == std::vector<std::uint16_t>{0, 20, 100, 255, 60, 61});
  CHECK(frame.TemperatureCelsiusAt(2, 0) == Approx(100.0f));
  CHECK(frame.TemperatureCelsiusAt(1, 1) == Approx(60.0f));
}

TEST_CASE("A camera frame's boxes and JPEG round-trip through its log line", "[drivers][replay]") {
  CameraFrame frame;
  frame.stamp_seconds = 3.5;
  frame.sensor_name = "front_camera";
  frame.width = 64;
  frame.height = 48;
  frame.jpeg = std::make_shared<const std::vector<std::uint8_t>>(*EncodeJpeg(cv::Mat(48, 64, CV_8UC3, cv::Scalar(10, 200, 30)), 80));
  frame.has_detections = true;
  frame.detections = {{cv::Rect2d(1.5, 2.25, 10, 20), ObjectClass::kGasCylinder, 0.9f},
                      {cv::Rect2d(30, 4, 8, 16), ObjectClass::kFireExtinguisher, 0.5f}};
  StatusOr<Record> r = ParseLine(FormatCamera(frame, true, "h"), {});
  INFO(r.status().message());
  REQUIRE(r.ok());
  const auto& back = std::get<CameraFrame>(*r);
  CHECK(back.width == 64);
  CHECK(back.has_detections);
  REQUIRE(back.detections.size() == 2);
  CHECK(back.detections[0].object_class == ObjectClass::kGasCylinder);
  CHECK(back.detections[0].box_pixels == frame.detections[0].box_pixels);
  CHECK(back.detections[1].object_class == ObjectClass::kFireExtinguisher);
  CHECK(back.detections[1].score == Approx(0.5));
  REQUIRE(back.jpeg);
  CHECK(*back.jpeg == *frame.jpeg);

  // Boxes only; and a frame that came with no boxes at all.
  r = ParseLine(FormatCamera(frame, false, "h"), {});
  REQUIRE(r.ok());
  CHECK_FALSE(std::get<CameraFrame>(*r).jpeg);
  CHECK(std::get<CameraFrame>(*r).detections.size() == 2);
  frame.has_detections = false;
  r = ParseLine(FormatCamera(frame, true, "h"), {});
  REQUIRE(r.ok());
  CHECK_FALSE(std::get<CameraFrame>(*r).has_detections);
  // A tool that needs no frames skips the lines without decoding them.
  ParseOptions skip;
  skip.decode_camera_lines = false;
  CHECK(std::holds_alternative<Unknown>(*ParseLine(FormatCamera(frame, true, "h"), skip)));
}

TEST_CASE("Corrupt camera lines are refused naming the field", "[drivers][replay]") {
  const std::string thermal = *FormatThermal(NoisyFrame(), "host");
  CameraFrame camera;
  camera.width = 64;
  camera.height = 48;
  camera.sensor_name = "cam";
  camera.has_detections = true;
  camera.detections = {{cv::Rect2d(1, 2, 10, 20), ObjectClass::kGasCylinder, 0.9f}};
  const std::string boxes = FormatCamera(camera, false, "h");
  const struct {
    std::string line, expected;
  } cases[] = {
      {Replace(thermal, " 32 24 ", " 33 24 "), "thermal PNG is 32x24, the line says 33x24"},
      {Replace(thermal, " 32 24 ", " 0 24 "), "field 'width' must be an integer in 1..8192"},
      {Replace(thermal, "thermal 32", "the/rmal 32"), "sensor_name"},
      {Replace(thermal, " iVBOR", " iVBOX"), "not a PNG"},
      {Replace(thermal, " iVBOR", " i$BOR"), "png_base64: base64 has a bad character"},
      {thermal.substr(0, thermal.size() / 2) + " 1 h 1", "png_base64"},
      {Replace(thermal, " 0.100000000 ", " -1 "), "kelvin_per_count must be in (0, 10]"},
      {"RICHMAP_THERMAL thermal 32 24 0.1 0", "line ends before field 'png_base64'"},
      {Replace(boxes, " gas_cylinder ", " bazooka "), "detection 0: unknown class 'bazooka'"},
      {Replace(boxes, "cam 64 48 1 ", "cam 64 48 5 "), "is not a number"},  // the stamp read as a box
      {Replace(boxes, "cam 64 48 1 ", "cam 64 48 -3 "), "num_detections must be '-' or an integer"},
      {Replace(boxes, " - 0.000000 h", " QUJD 0.000000 h"), "not a JPEG"},
      {Replace(boxes, " 0.9000 ", " nan "), "field 'score'"},
  };
  for (const auto& c : cases) {
    const StatusOr<Record> r = ParseLine(c.line, {});
    INFO(c.line.substr(0, 120) << " -> " << r.status().message());
    REQUIRE_FALSE(r.ok());
    CHECK(r.status().message().find(c.expected) != std::string::npos);
  }
}

}  // namespace
}  // namespace richmap::carmen

namespace richmap::codec {
namespace {

TEST_CASE("PNG decoding refuses colour, truncated and corrupt images with a message", "[drivers][replay]") {
  const std::vector<std::uint16_t> counts(64 * 48, 2931);
  const StatusOr<std::vector<std::uint8_t>> png = EncodePng(64, 48, 1, 16, counts.data());
  REQUIRE(png.ok());
  const StatusOr<GreyImage> back = DecodeGreyPng(*png);
  REQUIRE(back.ok());
  CHECK(back->pixels == counts);
  for (std::size_t cut : {png->size() / 2, png->size() - 13, std::size_t{40}}) {
    const StatusOr<GreyImage> r = DecodeGreyPng(std::vector<std::uint8_t>(png->begin(), png->begin() + cut));
    INFO(cut << " bytes: " << r.status().message());
    CHECK_FALSE(r.ok());
  }
  std::vector<std::uint8_t> flipped = *png;
  for (std::size_t i = 60; i < flipped.size(); i += 7) flipped[i] ^= 0x5a;
  CHECK_FALSE(DecodeGreyPng(flipped).ok());
  const std::vector<std::uint8_t> rgb_pixels(8 * 8 * 3, 100);
  const StatusOr<GreyImage> rgb = DecodeGreyPng(*EncodePng(8, 8, 3, 8, rgb_pixels.data()));
  REQUIRE_FALSE(rgb.ok());
  CHECK(rgb.status().message().find("single-channel grey") != std::string::npos);
  CHECK_FALSE(EncodePng(0, 8, 1, 8, rgb_pixels.data()).ok());
}

}  // namespace
}  // namespace richmap::codec
