// image_conversion: BGR / BGRA / grey cv::Mat → QImage with the exact pixel values, any row
// stride, a deep copy, and a typed error for what cannot be shown.
#include "vigil/core/error.h"
#include "vigil/widgets/common/image_conversion.h"

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

namespace {

using vigil::widgets::toQImage;

TEST(ImageConversion, BgrPixelsKeepTheirValues) {
  cv::Mat bgr(3, 4, CV_8UC3);
  for (int y = 0; y < bgr.rows; ++y)
    for (int x = 0; x < bgr.cols; ++x)
      bgr.at<cv::Vec3b>(y, x) = cv::Vec3b(static_cast<uchar>(10 * x + y),        // B
                                          static_cast<uchar>(100 + 10 * y + x),  // G
                                          static_cast<uchar>(200 + x + y));      // R
  const QImage image = toQImage(bgr);
  ASSERT_FALSE(image.isNull());
  EXPECT_EQ(image.width(), 4);
  EXPECT_EQ(image.height(), 3);
  EXPECT_EQ(image.format(), QImage::Format_RGB32);
  for (int y = 0; y < bgr.rows; ++y)
    for (int x = 0; x < bgr.cols; ++x) {
      const QRgb p = image.pixel(x, y);
      const cv::Vec3b& q = bgr.at<cv::Vec3b>(y, x);
      EXPECT_EQ(qBlue(p), q[0]) << x << "," << y;
      EXPECT_EQ(qGreen(p), q[1]) << x << "," << y;
      EXPECT_EQ(qRed(p), q[2]) << x << "," << y;
    }
}

TEST(ImageConversion, PureColoursAreNotSwapped) {
  cv::Mat bgr(1, 3, CV_8UC3);
  bgr.at<cv::Vec3b>(0, 0) = cv::Vec3b(255, 0, 0);  // blue
  bgr.at<cv::Vec3b>(0, 1) = cv::Vec3b(0, 255, 0);  // green
  bgr.at<cv::Vec3b>(0, 2) = cv::Vec3b(0, 0, 255);  // red
  const QImage image = toQImage(bgr);
  EXPECT_EQ(image.pixel(0, 0), qRgb(0, 0, 255));
  EXPECT_EQ(image.pixel(1, 0), qRgb(0, 255, 0));
  EXPECT_EQ(image.pixel(2, 0), qRgb(255, 0, 0));
}

TEST(ImageConversion, RegionOfALargerMatUsesItsStride) {
  cv::Mat big(10, 10, CV_8UC3, cv::Scalar(1, 2, 3));
  cv::Mat roi = big(cv::Rect(3, 2, 5, 4));
  roi.setTo(cv::Scalar(40, 50, 60));
  roi.at<cv::Vec3b>(3, 4) = cv::Vec3b(7, 8, 9);
  ASSERT_FALSE(roi.isContinuous());
  const QImage image = toQImage(roi);
  EXPECT_EQ(image.size(), QSize(5, 4));
  EXPECT_EQ(image.pixel(0, 0), qRgb(60, 50, 40));
  EXPECT_EQ(image.pixel(4, 3), qRgb(9, 8, 7));
  EXPECT_EQ(image.pixel(2, 1), qRgb(60, 50, 40));
}

TEST(ImageConversion, TheQImageOwnsItsPixels) {
  cv::Mat bgr(2, 2, CV_8UC3, cv::Scalar(10, 20, 30));
  const QImage image = toQImage(bgr);
  bgr.setTo(cv::Scalar(0, 0, 0));
  bgr.release();
  EXPECT_EQ(image.pixel(1, 1), qRgb(30, 20, 10));
}

TEST(ImageConversion, GreyAndBgra) {
  cv::Mat grey(2, 3, CV_8UC1);
  for (int i = 0; i < 6; ++i) grey.data[i] = static_cast<uchar>(40 * i);
  const QImage g = toQImage(grey);
  EXPECT_EQ(g.format(), QImage::Format_Grayscale8);
  EXPECT_EQ(qGray(g.pixel(2, 1)), 200);
  EXPECT_EQ(g.pixel(1, 0), qRgb(40, 40, 40));

  cv::Mat bgra(1, 1, CV_8UC4, cv::Scalar(11, 22, 33, 128));
  const QImage a = toQImage(bgra);
  EXPECT_EQ(a.format(), QImage::Format_ARGB32);
  EXPECT_EQ(a.pixel(0, 0), qRgba(33, 22, 11, 128));
}

TEST(ImageConversion, EmptyGivesANullImage) { EXPECT_TRUE(toQImage(cv::Mat()).isNull()); }

TEST(ImageConversion, OtherTypesAreRefusedWithAReason) {
  const cv::Mat normals(2, 2, CV_32FC3, cv::Scalar(0, 0, 1));
  try {
    toQImage(normals);
    FAIL() << "a float image was accepted";
  } catch (const vigil::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("3 channels"), std::string::npos) << e.what();
  }
}

}  // namespace
