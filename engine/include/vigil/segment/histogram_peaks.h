#pragma once
// Histogram peaks and valleys per channel (SPEC.md "Segmentation", thesis §4-2-1-2,
// l.5185-5270), and the thesis's threshold pipeline (§4-2-1-1, l.5040-5110).
//
// Peaks and valleys of one channel:
//  1. the channel is smoothed with a 5x5 median filter ("smooth each channel with a filter
//     size 5"), and its 256-bin histogram is median-filtered over 5 bins (figure 64 (c));
//  2. a peak is a local maximum of the smoothed histogram s (where its first derivative
//     changes sign; a flat top counts once, at its middle) whose first differences are
//     >= 0 on the `neighbours` (5) levels before it and <= 0 on the 5 levels after it, with
//     s rising over the five before and falling over the five after. (The thesis writes the
//     two signs the other way round; read literally that describes a valley, which it then
//     finds separately, so the geometric meaning is taken.) Levels outside 0..255 count 0.
//  3. valleys are the peaks, by the same rule, of the inverted histogram max(s) - s, at
//     levels 1..254 (an end of the range separates nothing); a valley's monotone
//     neighbourhood stops at an adjacent peak closer than 5 levels (narrow peaks of a
//     few flat colours would otherwise hide the empty gap between them);
//  4. thresholds: between two consecutive peaks, the valley with the lowest s (a threshold
//     t splits [0, t] from [t + 1, 255]); two peaks with no valley between them belong to
//     one class.
// With fewer than two peaks a channel has no threshold.

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "vigil/segment/auto_threshold.h"

namespace vigil::segment {

struct PeakOptions {
  int imageMedian = 5;      // median aperture on the channel (1 = none; 3 or 5)
  int histogramMedian = 5;  // median window on the histogram (1 = none; odd, <= 31)
  int neighbours = 5;       // monotone levels required on each side of a peak (1..32)
  void check() const;       // InputError outside those ranges
};

struct ChannelPeaks {
  std::vector<double> smoothed;  // 256 values, the histogram after step 1
  std::vector<int> peaks;        // levels, increasing
  std::vector<int> valleys;      // levels, increasing
  std::vector<int> thresholds;   // levels, increasing (one per separated pair of peaks)
};

// Steps 2-4 on an already smoothed 256-bin histogram.
ChannelPeaks peaksAndValleys(const std::vector<double>& smoothed, int neighbours = 5);
// Steps 1-4 on one channel of an 8-bit image (-1 grey, 0/1/2 = B/G/R, as channelHistogram).
ChannelPeaks channelPeaks(const cv::Mat& image, int channel, const PeakOptions& options = {});

// The thesis's threshold segmentation: pre-filter, threshold, erode then dilate with a 3x3
// rectangle `iterations` times, every connected region of one class filled with its own
// colour.
//  - channels Grey: one grey channel (BGR -> grey by luma); PerChannel: B, G and R
//    separately, each with its own thresholds; a pixel's class combines its level in every
//    channel (for one threshold per channel: the 8 above/below patterns).
//  - thresholds: Fixed (the thesis: 75 on grey; R 110, G 80, B 80 per channel), an ImageJ
//    method (one threshold per channel, Otsu among them), or Valleys (every valley
//    threshold of the channel: multi-level).
// Pixels below every threshold of every channel (class 0) are background: black, region 0.
enum class ChannelMode { Grey, PerChannel };
enum class ThresholdSource { Fixed, Method, Valleys };

struct RegionOptions {
  ChannelMode channels = ChannelMode::Grey;
  ThresholdSource source = ThresholdSource::Fixed;
  std::vector<int> fixed;        // Fixed: 1 value (grey) or 3 (B, G, R); empty = the thesis's
  ThresholdMethod method = ThresholdMethod::Otsu;
  int preFilter = 3;             // median aperture before thresholding (1 = none, 3, 5)
  bool gaussian = false;         // a 3x3 Gaussian instead of the median (thesis: either)
  int iterations = 2;            // erode + dilate rounds (0..20)
  PeakOptions peaks;             // Valleys
  void check() const;
};

struct RegionResult {
  std::vector<std::string> channelNames;        // {"grey"} or {"b", "g", "r"}
  std::vector<std::vector<int>> thresholds;     // per channel
  std::vector<ChannelPeaks> peaks;              // per channel (Valleys only)
  cv::Mat classes;   // CV_16U class of each pixel (0 = background)
  cv::Mat regions;   // CV_32S connected region id (0 = background)
  int regionCount = 0;
  cv::Mat coloured;  // CV_8UC3: every region its own colour, background black
};

// InputError: empty, not 8-bit, bad options, fixed values outside 0..255.
RegionResult segmentByThresholds(const cv::Mat& image, const RegionOptions& options);

}  // namespace vigil::segment
