#include "vigil/segment/histogram_peaks.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "vigil/core/error.h"

namespace vigil::segment {
namespace {

// s[i], or `pad` outside the range.
double at(const std::vector<double>& s, int i, double pad = 0.0) {
  return i < 0 || i >= static_cast<int>(s.size()) ? pad : s[static_cast<std::size_t>(i)];
}

// Peaks of s by the thesis's neighbour rule (header, step 2), within [lo, hi]. The
// monotone neighbourhood on each side ends early at a level in `stops` (valleys: the peaks
// either side, so a valley between two narrow peaks is not judged by the far flanks).
std::vector<int> findPeaks(const std::vector<double>& s, int neighbours, int lo, int hi, double pad,
                           const std::vector<int>& stops = {}) {
  std::vector<int> out;
  const int n = static_cast<int>(s.size());
  for (int i = 0; i < n;) {
    int j = i;  // the flat run [i, j]
    while (j + 1 < n && s[static_cast<std::size_t>(j + 1)] == s[static_cast<std::size_t>(i)]) ++j;
    const double top = s[static_cast<std::size_t>(i)];
    int left = neighbours, right = neighbours;
    for (int stop : stops) {
      if (stop < i) left = std::min(left, i - stop);
      if (stop > j) right = std::min(right, stop - j);
    }
    bool peak = top > 0.0 && at(s, i - 1, pad) < top && at(s, j + 1, pad) < top;
    for (int k = 1; peak && k <= left; ++k) peak = at(s, i - k, pad) <= at(s, i - k + 1, pad);
    for (int k = 1; peak && k <= right; ++k) peak = at(s, j + k, pad) <= at(s, j + k - 1, pad);
    peak = peak && at(s, i - left, pad) < top && at(s, j + right, pad) < top;
    const int middle = (i + j) / 2;
    if (peak && middle >= lo && middle <= hi) out.push_back(middle);
    i = j + 1;
  }
  return out;
}

cv::Mat plane(const cv::Mat& image, int channel) {
  cv::Mat p;
  if (channel < 0) {
    if (image.channels() == 1) p = image;
    else if (image.channels() == 3) cv::cvtColor(image, p, cv::COLOR_BGR2GRAY);
    else if (image.channels() == 4) cv::cvtColor(image, p, cv::COLOR_BGRA2GRAY);
    else throw InputError("image has " + std::to_string(image.channels()) + " channels; need 1, 3 or 4");
  } else {
    checkInput(image.channels() >= 3, "a grey image has no b, g or r channel (use grey)");
    cv::extractChannel(image, p, channel);
  }
  return p;
}

void checkImage(const cv::Mat& image) {
  checkInput(!image.empty(), "image is empty");
  checkInput(image.depth() == CV_8U, "image is not 8-bit per channel; convert it to 8-bit first");
}

// Distinct, stable colours: hues by the golden angle, alternating brightness.
cv::Vec3b regionColour(int id) {
  const double hue = std::fmod(id * 137.50776405, 360.0);
  cv::Mat hsv(1, 1, CV_8UC3, cv::Scalar(hue / 2.0, 200, id % 2 ? 255 : 190)), bgr;
  cv::cvtColor(hsv, bgr, cv::COLOR_HSV2BGR);
  return bgr.at<cv::Vec3b>(0, 0);
}

}  // namespace

void PeakOptions::check() const {
  checkInput(imageMedian == 1 || imageMedian == 3 || imageMedian == 5, "the channel median must be 1, 3 or 5");
  checkInput(histogramMedian >= 1 && histogramMedian <= 31 && histogramMedian % 2 == 1,
             "the histogram median window must be odd, 1..31");
  checkInput(neighbours >= 1 && neighbours <= 32, "peak neighbours must lie in 1..32");
}

ChannelPeaks peaksAndValleys(const std::vector<double>& smoothed, int neighbours) {
  checkInput(smoothed.size() == 256, "a channel histogram has 256 levels");
  checkInput(neighbours >= 1 && neighbours <= 32, "peak neighbours must lie in 1..32");
  ChannelPeaks r;
  r.smoothed = smoothed;
  r.peaks = findPeaks(smoothed, neighbours, 0, 255, 0.0);
  const double top = *std::max_element(smoothed.begin(), smoothed.end());
  std::vector<double> inverted(256);
  for (std::size_t i = 0; i < 256; ++i) inverted[i] = top - smoothed[i];
  // Outside the range the histogram is empty, which inverts to the top: the ends are no
  // valleys.
  r.valleys = findPeaks(inverted, neighbours, 1, 254, top, r.peaks);
  for (std::size_t p = 0; p + 1 < r.peaks.size(); ++p) {
    int best = -1;
    for (int v : r.valleys)
      if (v > r.peaks[p] && v < r.peaks[p + 1] &&
          (best < 0 || smoothed[static_cast<std::size_t>(v)] < smoothed[static_cast<std::size_t>(best)]))
        best = v;
    if (best >= 0) r.thresholds.push_back(best);
  }
  return r;
}

ChannelPeaks channelPeaks(const cv::Mat& image, int channel, const PeakOptions& options) {
  checkImage(image);
  options.check();
  cv::Mat p = plane(image, channel);
  if (options.imageMedian > 1) cv::medianBlur(p, p, options.imageMedian);
  std::vector<double> h(256, 0.0);
  for (int y = 0; y < p.rows; ++y) {
    const std::uint8_t* row = p.ptr<std::uint8_t>(y);
    for (int x = 0; x < p.cols; ++x) h[row[x]] += 1.0;
  }
  std::vector<double> s(256);
  const int half = options.histogramMedian / 2;
  std::vector<double> window;
  for (int i = 0; i < 256; ++i) {
    window.clear();
    for (int k = -half; k <= half; ++k) window.push_back(at(h, i + k));
    std::nth_element(window.begin(), window.begin() + half, window.end());
    s[static_cast<std::size_t>(i)] = window[static_cast<std::size_t>(half)];
  }
  return peaksAndValleys(s, options.neighbours);
}

void RegionOptions::check() const {
  checkInput(preFilter == 1 || preFilter == 3 || preFilter == 5, "the pre-filter aperture must be 1, 3 or 5");
  checkInput(iterations >= 0 && iterations <= 20, "erode/dilate iterations must lie in 0..20");
  if (source == ThresholdSource::Fixed && !fixed.empty()) {
    const std::size_t want = channels == ChannelMode::Grey ? 1 : 3;
    checkInput(fixed.size() == want, channels == ChannelMode::Grey
                                         ? "give one fixed threshold for grey"
                                         : "give three fixed thresholds (b,g,r) per channel");
    for (int t : fixed) checkInput(t >= 0 && t <= 255, "fixed thresholds must lie in 0..255, got " + std::to_string(t));
  }
  if (source == ThresholdSource::Valleys) peaks.check();
}

RegionResult segmentByThresholds(const cv::Mat& image, const RegionOptions& options) {
  checkImage(image);
  options.check();
  checkInput(options.channels == ChannelMode::Grey || image.channels() >= 3,
             "per-channel thresholds need a colour image");
  RegionResult r;
  std::vector<int> channels;
  if (options.channels == ChannelMode::Grey) channels = {-1}, r.channelNames = {"grey"};
  else channels = {0, 1, 2}, r.channelNames = {"b", "g", "r"};
  const std::vector<int> thesisFixed = options.channels == ChannelMode::Grey ? std::vector<int>{75}
                                                                             : std::vector<int>{80, 80, 110};
  const cv::Mat kernel = cv::getStructuringElement(cv::MORPH_RECT, {3, 3});
  r.classes = cv::Mat::zeros(image.size(), CV_16U);
  int radix = 1;
  for (std::size_t c = 0; c < channels.size(); ++c) {
    cv::Mat p = plane(image, channels[c]);
    if (options.preFilter > 1) {
      if (options.gaussian) cv::GaussianBlur(p, p, {options.preFilter, options.preFilter}, 0);
      else cv::medianBlur(p, p, options.preFilter);
    }
    std::vector<int> t;
    switch (options.source) {
      case ThresholdSource::Fixed:
        t = {options.fixed.empty() ? thesisFixed[c] : options.fixed[c]};
        break;
      case ThresholdSource::Method:
        t = {autoThreshold(channelHistogram(p, -1), options.method)};
        break;
      case ThresholdSource::Valleys: {
        ChannelPeaks peaks = channelPeaks(image, channels[c], options.peaks);
        t = peaks.thresholds;
        r.peaks.push_back(std::move(peaks));
        break;
      }
    }
    r.thresholds.push_back(t);
    // Level of each pixel = number of thresholds it exceeds, each "above" mask cleaned by
    // erode-then-dilate (an opening, which keeps the nested masks nested).
    cv::Mat level = cv::Mat::zeros(image.size(), CV_16U);
    for (int threshold : t) {
      cv::Mat above = p > threshold;
      for (int i = 0; i < options.iterations; ++i) {
        cv::erode(above, above, kernel);
        cv::dilate(above, above, kernel);
      }
      cv::add(level, cv::Scalar(1), level, above);
    }
    checkInput(radix * static_cast<int>(t.size() + 1) <= 65535, "too many threshold classes");
    cv::Mat scaled;
    level.convertTo(scaled, CV_16U, radix);
    r.classes += scaled;
    radix *= static_cast<int>(t.size() + 1);
  }
  // Connected regions of one class (8-connected), class 0 excluded.
  r.regions = cv::Mat::zeros(image.size(), CV_32S);
  int next = 0;
  std::vector<cv::Point> stack;
  for (int y = 0; y < image.rows; ++y)
    for (int x = 0; x < image.cols; ++x) {
      const std::uint16_t k = r.classes.at<std::uint16_t>(y, x);
      if (k == 0 || r.regions.at<int>(y, x) != 0) continue;
      ++next;
      stack.assign(1, {x, y});
      r.regions.at<int>(y, x) = next;
      while (!stack.empty()) {
        const cv::Point q = stack.back();
        stack.pop_back();
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) {
            const int nx = q.x + dx, ny = q.y + dy;
            if (nx < 0 || ny < 0 || nx >= image.cols || ny >= image.rows) continue;
            if (r.regions.at<int>(ny, nx) != 0 || r.classes.at<std::uint16_t>(ny, nx) != k) continue;
            r.regions.at<int>(ny, nx) = next;
            stack.push_back({nx, ny});
          }
      }
    }
  r.regionCount = next;
  std::vector<cv::Vec3b> palette(static_cast<std::size_t>(next) + 1, cv::Vec3b(0, 0, 0));
  for (int i = 1; i <= next; ++i) palette[static_cast<std::size_t>(i)] = regionColour(i);
  r.coloured.create(image.size(), CV_8UC3);
  for (int y = 0; y < image.rows; ++y)
    for (int x = 0; x < image.cols; ++x)
      r.coloured.at<cv::Vec3b>(y, x) = palette[static_cast<std::size_t>(r.regions.at<int>(y, x))];
  return r;
}

}  // namespace vigil::segment
