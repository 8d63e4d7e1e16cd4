#include "server/video/video_frame.h"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

namespace richmap::server {
namespace {

TEST_CASE("A video message carries its overlay between header and JPEG", "[server][protocol]") {
  const std::vector<std::uint8_t> jpeg = {0xFF, 0xD8, 1, 2, 3, 0xFF, 0xD9};
  Detection box{cv::Rect2d(10, 20, 30, 40), ObjectClass::kGasCylinder, 0.87f};
  ProjectedBeam seen;
  seen.visible = true;
  seen.pixel = {158.24, 131.0};
  ProjectedBeam hidden = seen;
  hidden.visible = false;
  const std::string overlay = OverlayJson({box}, {seen, hidden}, 41.225);
  const std::vector<std::uint8_t> message = EncodeVideoMessage(Feed::kVisible, 41.25, 1280, 720, 0, 0, jpeg, overlay);
  REQUIRE(message[0] == kVideoMessageType);
  const std::size_t offset = VideoJpegOffset(message);
  REQUIRE(offset == kVideoHeaderBytes + overlay.size());
  CHECK(std::vector<std::uint8_t>(message.begin() + static_cast<std::ptrdiff_t>(offset), message.end()) == jpeg);
  const nlohmann::json j = nlohmann::json::parse(
      std::string(message.begin() + kVideoHeaderBytes, message.begin() + static_cast<std::ptrdiff_t>(offset)));
  CHECK(j["type"] == "overlay");
  REQUIRE(j["boxes"].size() == 1);
  CHECK(j["boxes"][0]["class"] == "gas_cylinder");
  CHECK(j["boxes"][0]["h"] == 40.0);
  REQUIRE(j["laser"].size() == 1);  // the hidden beam is not drawn
  CHECK(j["laser"][0][0] == 158.2);
  CHECK(j["laser_t"] == 41.225);

  // Without an overlay the JPEG follows the header at once; a malformed message gives 0.
  CHECK(VideoJpegOffset(EncodeVideoMessage(Feed::kThermal, 1.0, 320, 240, 0, 150, jpeg)) == kVideoHeaderBytes);
  std::vector<std::uint8_t> cut(message.begin(), message.begin() + 30);
  CHECK(VideoJpegOffset(cut) == 0);
  CHECK(VideoJpegOffset({1, 2, 3}) == 0);
  // An overlay too long for its u16 length is dropped, never cut into the JPEG.
  const std::vector<std::uint8_t> huge = EncodeVideoMessage(Feed::kVisible, 1.0, 1, 1, 0, 0, jpeg, std::string(70000, 'x'));
  CHECK(VideoJpegOffset(huge) == kVideoHeaderBytes);
}

}  // namespace
}  // namespace richmap::server
