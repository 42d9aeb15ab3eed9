// Real camera sources on files: a video that ends, an image folder, sources that do not
// exist.
#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>
#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <thread>

#include "temp_dir.h"
#include "vigil/core/error.h"
#include "vigil/hw/camera_sources.h"
#include "vigil/hw/device_error.h"

namespace vigil::hw {
namespace {

TEST(OpenCvSource, AVideoFileThatEndsIsAnErrorNotAHang) {
  test::TempDir dir;
  const std::string path = dir.file("clip.avi");
  {
    cv::VideoWriter writer(path, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 10.0, cv::Size(64, 48));
    ASSERT_TRUE(writer.isOpened());
    for (int i = 0; i < 3; ++i) writer.write(cv::Mat(48, 64, CV_8UC3, cv::Scalar(40 * i, 80, 120)));
  }
  OpenCvSourceOptions o;
  o.spec = path;
  auto source = openOpenCvSource(o);
  int frames = 0;
  try {
    for (int i = 0; i < 10; ++i) {
      auto f = source->grab(std::chrono::milliseconds(500));
      ASSERT_TRUE(f);
      EXPECT_EQ(f->image.size(), cv::Size(64, 48));
      EXPECT_EQ(f->sequence, static_cast<std::uint64_t>(++frames));
    }
    FAIL() << "the file has 3 frames";
  } catch (const DeviceError& e) {
    EXPECT_NE(std::string(e.what()).find("ended"), std::string::npos);
  }
  EXPECT_EQ(frames, 3);
}

TEST(OpenCvSource, MissingSourcesAreNamedInTheError) {
  OpenCvSourceOptions o;
  o.spec = "/no/such/video.mp4";
  EXPECT_THROW(openOpenCvSource(o), DeviceError);
  o.spec = "57";
  try {
    openOpenCvSource(o);
    FAIL();
  } catch (const DeviceError& e) {
    EXPECT_NE(std::string(e.what()).find("camera 57"), std::string::npos);
  }
  // Nothing listens on this loopback port: refused or timed out, never a hang.
  o.spec = "rtsp://127.0.0.1:9/none";
  o.openTimeout = std::chrono::milliseconds(1000);
  EXPECT_THROW(openOpenCvSource(o), DeviceError);
}

// A loopback server that accepts connections and never answers: opening a stream from it
// must end with an error after the open time-out, not hang.
TEST(OpenCvSource, AStreamThatNeverAnswersTimesOut) {
  const int server = ::socket(AF_INET, SOCK_STREAM, 0);
  ASSERT_GE(server, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  addr.sin_port = 0;
  ASSERT_EQ(::bind(server, reinterpret_cast<sockaddr*>(&addr), sizeof addr), 0);
  ASSERT_EQ(::listen(server, 4), 0);
  socklen_t len = sizeof addr;
  ::getsockname(server, reinterpret_cast<sockaddr*>(&addr), &len);
  std::atomic<bool> stop{false};
  std::thread silent([&] {
    std::vector<int> clients;
    while (!stop) {
      pollfd p{server, POLLIN, 0};
      if (::poll(&p, 1, 50) > 0) clients.push_back(::accept(server, nullptr, nullptr));
    }
    for (int c : clients) ::close(c);
  });
  OpenCvSourceOptions o;
  o.spec = "rtsp://127.0.0.1:" + std::to_string(ntohs(addr.sin_port)) + "/camera";
  o.openTimeout = std::chrono::milliseconds(1500);
  EXPECT_THROW(openOpenCvSource(o), DeviceError);
  stop = true;
  silent.join();
  ::close(server);
}

TEST(FolderSource, ImagesInNameOrderThenTheEnd) {
  test::TempDir dir;
  for (int i : {2, 0, 1})
    cv::imwrite(dir.file("f" + std::to_string(i) + ".png"), cv::Mat(8, 8, CV_8UC3, cv::Scalar(i * 50, 0, 0)));
  auto source = openFolderSource(dir.path(), 200.0, false);
  for (int i = 0; i < 3; ++i) {
    auto f = source->grab(std::chrono::milliseconds(500));
    ASSERT_TRUE(f);
    EXPECT_EQ(f->image.at<cv::Vec3b>(0, 0)[0], i * 50);
  }
  EXPECT_THROW(source->grab(std::chrono::milliseconds(100)), DeviceError);
  auto looping = openFolderSource(dir.path(), 200.0, true);
  for (int i = 0; i < 5; ++i) ASSERT_TRUE(looping->grab(std::chrono::milliseconds(500)));
  test::TempDir empty;
  EXPECT_THROW(openFolderSource(empty.path()), InputError);
  EXPECT_THROW(openFolderSource(dir.file("nope")), InputError);
}

}  // namespace
}  // namespace vigil::hw
