#include "mapping/sensor/jpeg_codec.h"

#include <catch2/catch.hpp>
#include <opencv2/imgproc.hpp>

#include "mapping/sensor/camera_frame.h"

namespace richmap {
namespace {

cv::Mat TestImage() {
  cv::Mat image(120, 160, CV_8UC3, cv::Scalar(40, 80, 160));
  cv::rectangle(image, cv::Rect(40, 30, 50, 40), cv::Scalar(250, 250, 250), cv::FILLED);
  return image;
}

TEST_CASE("EncodeJpeg then DecodeJpeg gives back the image within JPEG loss", "[mapping][sensor]") {
  const cv::Mat image = TestImage();
  StatusOr<std::vector<std::uint8_t>> jpeg = EncodeJpeg(image, 90);
  REQUIRE(jpeg.ok());
  StatusOr<cv::Mat> decoded = DecodeJpeg(jpeg->data(), jpeg->size());
  REQUIRE(decoded.ok());
  REQUIRE(decoded->size() == image.size());
  cv::Mat diff;
  cv::absdiff(*decoded, image, diff);
  CHECK(cv::mean(diff)[0] < 4.0);
}

TEST_CASE("DecodeCameraFrame reports corrupt, empty and mis-sized frames without crashing", "[mapping][sensor]") {
  StatusOr<std::vector<std::uint8_t>> jpeg = EncodeJpeg(TestImage(), 80);
  REQUIRE(jpeg.ok());
  CameraFrame frame;
  frame.sensor_name = "front_camera";
  frame.width = 160;
  frame.height = 120;
  frame.jpeg = std::make_shared<const std::vector<std::uint8_t>>(*jpeg);
  CHECK(DecodeCameraFrame(frame).ok());

  frame.width = 1280;
  CHECK_THAT(DecodeCameraFrame(frame).status().message(), Catch::Contains("announced 1280x120"));
  frame.width = 160;

  frame.jpeg = std::make_shared<const std::vector<std::uint8_t>>(std::vector<std::uint8_t>{1, 2, 3, 4, 5});
  CHECK_THAT(DecodeCameraFrame(frame).status().message(), Catch::Contains("front_camera") && Catch::Contains("not a JPEG"));

  frame.jpeg = std::make_shared<const std::vector<std::uint8_t>>();
  CHECK_FALSE(DecodeCameraFrame(frame).ok());
  frame.jpeg.reset();
  CHECK_FALSE(DecodeCameraFrame(frame).ok());

  // Every truncation of a valid JPEG decodes or fails cleanly.
  for (std::size_t n = 0; n < jpeg->size(); n += 37) {
    std::vector<std::uint8_t> cut(jpeg->begin(), jpeg->begin() + n);
    frame.jpeg = std::make_shared<const std::vector<std::uint8_t>>(cut);
    (void)DecodeCameraFrame(frame);
  }
  // Flipped bytes in the entropy-coded data too.
  std::vector<std::uint8_t> flipped = *jpeg;
  for (std::size_t i = flipped.size() / 3; i < flipped.size(); i += 11) flipped[i] ^= 0x5a;
  frame.jpeg = std::make_shared<const std::vector<std::uint8_t>>(flipped);
  (void)DecodeCameraFrame(frame);
  SUCCEED("no crash on truncated or corrupted JPEG data");
}

}  // namespace
}  // namespace richmap
