// ImageJ's Auto_Threshold methods on a 256-bin histogram (see auto_threshold.h for the
// semantics and quirks kept). Written from the published algorithms and ImageJ's
// behaviour; comments name where ImageJ's arithmetic is reproduced on purpose.
#include "vigil/segment/auto_threshold.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>

#include "vigil/core/error.h"

namespace vigil::segment {

namespace {

using H = std::vector<double>;  // counts as doubles (exact up to 2^53)
constexpr int L = 256;
constexpr double kDblEps = 2.220446049250313e-16;

H normalised(const H& h) {
  double total = 0.0;
  for (double v : h) total += v;
  H p(L);
  for (int i = 0; i < L; ++i) p[i] = h[i] / total;
  return p;
}

// IJ_IsoData: the original ImageJ iterative intermeans (levels 0 and 255 ignored).
int ijIsoData(H data) {
  data[0] = 0;
  data[L - 1] = 0;
  int min = 0;
  while (data[min] == 0 && min < L - 1) ++min;
  int max = L - 1;
  while (data[max] == 0 && max > 0) --max;
  if (min >= max) return L / 2;
  int moving = min;
  double result = 0.0;
  do {
    double s1 = 0, s2 = 0, s3 = 0, s4 = 0;
    for (int i = min; i <= moving; ++i) s1 += i * data[i], s2 += data[i];
    for (int i = moving + 1; i <= max; ++i) s3 += i * data[i], s4 += data[i];
    result = (s1 / s2 + s3 / s4) / 2.0;
    ++moving;
  } while ((moving + 1) <= result && moving < max - 1);
  return static_cast<int>(std::lround(result));
}

int defaultIsoData(const H& data) {
  H d = data;
  int mode = 0;
  double maxCount = 0;
  for (int i = 0; i < L; ++i)
    if (d[i] > maxCount) maxCount = d[i], mode = i;
  double second = 0;
  for (int i = 0; i < L; ++i)
    if (d[i] > second && i != mode) second = d[i];
  if (maxCount > second * 2 && second != 0) d[mode] = std::trunc(second * 1.5);  // Java (int)
  return ijIsoData(d);
}

int huang(const H& data) {
  int first = 0, last = L - 1;
  for (int i = 0; i < L; ++i)
    if (data[i] != 0) { first = i; break; }
  for (int i = L - 1; i >= first; --i)
    if (data[i] != 0) { last = i; break; }
  const double term = 1.0 / static_cast<double>(last - first);
  H mu0(L, 0.0), mu1(L, 0.0);
  double sum = 0, num = 0;
  for (int i = first; i < L; ++i) {
    sum += i * data[i];
    num += data[i];
    mu0[i] = sum / num;
  }
  sum = num = 0;
  for (int i = last; i > 0; --i) {
    sum += i * data[i];
    num += data[i];
    mu1[i - 1] = sum / num;
  }
  auto fuzzy = [&](int i, double mu) {
    const double u = 1.0 / (1.0 + term * std::abs(i - mu));
    if (u < 1e-06 || u > 0.999999) return 0.0;
    return data[i] * (-u * std::log(u) - (1.0 - u) * std::log(1.0 - u));
  };
  int threshold = -1;
  double minEnt = std::numeric_limits<double>::max();
  for (int t = 0; t < L; ++t) {
    double ent = 0.0;
    for (int i = 0; i <= t; ++i) ent += fuzzy(i, mu0[t]);
    for (int i = t + 1; i < L; ++i) ent += fuzzy(i, mu1[t]);
    if (ent < minEnt) minEnt = ent, threshold = t;
  }
  return threshold;
}

bool bimodal(const H& y) {
  int modes = 0;
  for (int k = 1; k < L - 1; ++k)
    if (y[k - 1] < y[k] && y[k + 1] < y[k] && ++modes > 2) return false;
  return modes == 2;
}

// 3-point running mean, in place from the left as ImageJ's Intermodes does it (each new
// value uses the already smoothed left neighbour's *old* value kept aside).
void smoothIntermodes(H& h) {
  double previous = 0, current = 0, next = h[0];
  for (int i = 0; i < L - 1; ++i) {
    previous = current;
    current = next;
    next = h[i + 1];
    h[i] = (previous + current + next) / 3;
  }
  h[L - 1] = (current + next) / 3;
}

int intermodes(const H& data) {
  H h = data;
  int iter = 0;
  while (!bimodal(h)) {
    smoothIntermodes(h);
    if (++iter > 10000) return -1;
  }
  int tt = 0;
  for (int i = 1; i < L - 1; ++i)
    if (h[i - 1] < h[i] && h[i + 1] < h[i]) tt += i;
  return static_cast<int>(std::floor(tt / 2.0));
}

int minimum(const H& data) {
  H h = data, t(L);
  int max = -1;
  for (int i = 0; i < L; ++i)
    if (data[i] > 0) max = i;
  int iter = 0;
  while (!bimodal(h)) {
    for (int i = 1; i < L - 1; ++i) t[i] = (h[i - 1] + h[i] + h[i + 1]) / 3;
    t[0] = (h[0] + h[1]) / 3;              // 0 outside
    t[L - 1] = (h[L - 2] + h[L - 1]) / 3;  // 0 outside
    h = t;
    if (++iter > 10000) return -1;
  }
  for (int i = 1; i < max; ++i)
    if (h[i - 1] > h[i] && h[i + 1] >= h[i]) return i;
  return -1;
}

// Auto_Threshold's IsoData, with ImageJ's integer class means.
int isoData(const H& data) {
  int g = 0;
  for (int i = 1; i < L; ++i)
    if (data[i] > 0) { g = i + 1; break; }
  while (true) {
    double totl = 0, l = 0, toth = 0, h = 0;
    for (int i = 0; i < g; ++i) totl += data[i], l += data[i] * i;
    for (int i = g + 1; i < L; ++i) toth += data[i], h += data[i] * i;
    if (totl > 0 && toth > 0) {
      const double li = std::floor(l / totl), hi = std::floor(h / toth);  // Java int division
      if (g == static_cast<int>(std::floor((li + hi) / 2.0 + 0.5))) break;  // Math.round
    }
    ++g;
    if (g > L - 2) return -1;
  }
  return g;
}

int li(const H& data) {
  double n = 0, mean = 0;
  for (int i = 0; i < L; ++i) n += data[i], mean += i * data[i];
  mean /= n;
  double next = mean, old = 0;
  int threshold = 0;
  int guard = 0;
  do {
    old = next;
    threshold = static_cast<int>(old + 0.5);
    double sb = 0, nb = 0, so = 0, no = 0;
    for (int i = 0; i <= threshold && i < L; ++i) sb += i * data[i], nb += data[i];
    for (int i = std::max(threshold + 1, 0); i < L; ++i) so += i * data[i], no += data[i];
    const double mb = nb == 0 ? 0.0 : sb / nb, mo = no == 0 ? 0.0 : so / no;
    const double temp = (mb - mo) / (std::log(mb) - std::log(mo));
    if (!std::isfinite(temp)) break;  // a class at level 0 only: ImageJ yields NaN; keep t
    next = temp < -kDblEps ? std::trunc(temp - 0.5) : std::trunc(temp + 0.5);
  } while (std::abs(next - old) > 0.5 && ++guard < 1000);
  return threshold;
}

struct Cumulative {
  H p, p1, p2;
  int first = 0, last = L - 1;
  explicit Cumulative(const H& data) : p(normalised(data)), p1(L), p2(L) {
    p1[0] = p[0];
    p2[0] = 1.0 - p1[0];
    for (int i = 1; i < L; ++i) p1[i] = p1[i - 1] + p[i], p2[i] = 1.0 - p1[i];
    for (int i = 0; i < L; ++i)
      if (!(std::abs(p1[i]) < kDblEps)) { first = i; break; }
    for (int i = L - 1; i >= first; --i)
      if (!(std::abs(p2[i]) < kDblEps)) { last = i; break; }
  }
};

int maxEntropyCore(const H& data, const Cumulative& c, double startMax) {
  int threshold = -1;
  double maxEnt = startMax;
  for (int t = c.first; t <= c.last; ++t) {
    double back = 0.0, obj = 0.0;
    for (int i = 0; i <= t; ++i)
      if (data[i] != 0) back -= (c.p[i] / c.p1[t]) * std::log(c.p[i] / c.p1[t]);
    for (int i = t + 1; i < L; ++i)
      if (data[i] != 0) obj -= (c.p[i] / c.p2[t]) * std::log(c.p[i] / c.p2[t]);
    if (maxEnt < back + obj) maxEnt = back + obj, threshold = t;
  }
  return threshold;
}

int maxEntropy(const H& data) {
  return maxEntropyCore(data, Cumulative(data), std::numeric_limits<double>::denorm_min());  // Java Double.MIN_VALUE
}

int mean(const H& data) {
  double tot = 0, sum = 0;
  for (int i = 0; i < L; ++i) tot += data[i], sum += i * data[i];
  return static_cast<int>(std::floor(std::floor(sum / tot)));  // ImageJ: long division
}

double partA(const H& y, int j) {
  double x = 0;
  for (int i = 0; i <= std::min(j, L - 1); ++i) x += y[i];
  return x;
}
double partB(const H& y, int j) {
  double x = 0;
  for (int i = 0; i <= std::min(j, L - 1); ++i) x += i * y[i];
  return x;
}
double partC(const H& y, int j) {
  double x = 0;
  for (int i = 0; i <= std::min(j, L - 1); ++i) x += static_cast<double>(i) * i * y[i];
  return x;
}

int minErrorI(const H& data) {
  int threshold = mean(data);
  int previous = -2;
  int guard = 0;
  const double aAll = partA(data, L - 1), bAll = partB(data, L - 1), cAll = partC(data, L - 1);
  while (threshold != previous && ++guard < 10000) {
    const double a = partA(data, threshold), b = partB(data, threshold), cc = partC(data, threshold);
    const double mu = b / a, nu = (bAll - b) / (aAll - a);
    const double p = a / aAll, q = (aAll - a) / aAll;
    const double sigma2 = cc / a - mu * mu, tau2 = (cAll - cc) / (aAll - a) - nu * nu;
    const double w0 = 1.0 / sigma2 - 1.0 / tau2, w1 = mu / sigma2 - nu / tau2;
    const double w2 = mu * mu / sigma2 - nu * nu / tau2 + std::log10((sigma2 * q * q) / (tau2 * p * p));
    const double sq = w1 * w1 - w0 * w2;
    if (sq < 0) return threshold;  // imaginary: keep the current one
    previous = threshold;
    const double temp = (w1 + std::sqrt(sq)) / w0;
    if (std::isnan(temp)) threshold = previous;
    else if (!std::isfinite(temp) || std::abs(temp) > 1e9) return previous;  // Vigil: no overflow
    else threshold = static_cast<int>(std::floor(temp));
    if (threshold < 0 || threshold > L - 1) return previous;  // Vigil: stay in the histogram
  }
  return threshold;
}

int moments(const H& data) {
  const H h = normalised(data);
  double m1 = 0, m2 = 0, m3 = 0;
  const double m0 = 1.0;
  for (int i = 0; i < L; ++i) {
    const double di = i;
    m1 += di * h[i];
    m2 += di * di * h[i];
    m3 += di * di * di * h[i];
  }
  const double cd = m0 * m2 - m1 * m1;
  const double c0 = (-m2 * m2 + m1 * m3) / cd;
  const double c1 = (m0 * -m3 + m2 * m1) / cd;
  const double z0 = 0.5 * (-c1 - std::sqrt(c1 * c1 - 4.0 * c0));
  const double z1 = 0.5 * (-c1 + std::sqrt(c1 * c1 - 4.0 * c0));
  const double p0 = (z1 - m1) / (z1 - z0);
  double sum = 0;
  for (int i = 0; i < L; ++i) {
    sum += h[i];
    if (sum > p0) return i;
  }
  return -1;
}

int otsu(const H& data) {
  const H h = normalised(data);
  H cnh(L), mu(L);
  cnh[0] = h[0];
  for (int i = 1; i < L; ++i) cnh[i] = cnh[i - 1] + h[i];
  mu[0] = 0.0;
  for (int i = 1; i < L; ++i) mu[i] = mu[i - 1] + i * h[i];
  const double total = mu[L - 1];
  int threshold = -1;
  double maxBcv = 0.0;
  for (int i = 0; i < L; ++i) {
    double bcv = total * cnh[i] - mu[i];
    bcv *= bcv / (cnh[i] * (1.0 - cnh[i]));  // NaN / inf at the ends never win (as in Java)
    if (maxBcv < bcv) maxBcv = bcv, threshold = i;
  }
  return threshold;
}

int percentile(const H& data) {
  double total = 0;
  for (double v : data) total += v;
  int threshold = -1;
  double best = 1.0, partial = 0.0;
  for (int i = 0; i < L; ++i) {
    partial += data[i];
    const double a = std::abs(partial / total - 0.5);
    if (a < best) best = a, threshold = i;
  }
  return threshold;
}

int renyiEntropy(const H& data) {
  const Cumulative c(data);
  int t2 = maxEntropyCore(data, c, 0.0);
  if (t2 < 0) t2 = 0;  // ImageJ starts this one at 0
  auto renyi = [&](double alpha) {
    const double term = 1.0 / (1.0 - alpha);
    int threshold = 0;
    double maxEnt = 0.0;
    for (int t = c.first; t <= c.last; ++t) {
      double back = 0.0, obj = 0.0;
      if (alpha == 0.5) {
        for (int i = 0; i <= t; ++i) back += std::sqrt(c.p[i] / c.p1[t]);
        for (int i = t + 1; i < L; ++i) obj += std::sqrt(c.p[i] / c.p2[t]);
      } else {
        for (int i = 0; i <= t; ++i) back += (c.p[i] * c.p[i]) / (c.p1[t] * c.p1[t]);
        for (int i = t + 1; i < L; ++i) obj += (c.p[i] * c.p[i]) / (c.p2[t] * c.p2[t]);
      }
      const double prod = back * obj;
      const double ent = term * (prod > 0.0 ? std::log(prod) : 0.0);
      if (ent > maxEnt) maxEnt = ent, threshold = t;
    }
    return threshold;
  };
  int t1 = renyi(0.5), t3 = renyi(2.0);
  if (t2 < t1) std::swap(t1, t2);
  if (t3 < t2) std::swap(t2, t3);
  if (t2 < t1) std::swap(t1, t2);
  int b1, b2, b3;
  if (std::abs(t1 - t2) <= 5) {
    if (std::abs(t2 - t3) <= 5) b1 = 1, b2 = 2, b3 = 1;
    else b1 = 0, b2 = 1, b3 = 3;
  } else {
    if (std::abs(t2 - t3) <= 5) b1 = 3, b2 = 1, b3 = 0;
    else b1 = 1, b2 = 2, b3 = 1;
  }
  const double omega = c.p1[t3] - c.p1[t1];
  return static_cast<int>(t1 * (c.p1[t1] + 0.25 * omega * b1) + 0.25 * t2 * omega * b2 +
                          t3 * (c.p2[t3] + 0.25 * omega * b3));
}

int shanbhag(const H& data) {
  const Cumulative c(data);
  int threshold = -1;
  double minEnt = std::numeric_limits<double>::max();
  for (int t = c.first; t <= c.last; ++t) {
    double back = 0.0, term = 0.5 / c.p1[t];
    for (int i = 1; i <= t; ++i) back -= c.p[i] * std::log(1.0 - term * c.p1[i - 1]);
    back *= term;
    double obj = 0.0;
    term = 0.5 / c.p2[t];
    for (int i = t + 1; i < L; ++i) obj -= c.p[i] * std::log(1.0 - term * c.p2[i]);
    obj *= term;
    const double ent = std::abs(back - obj);
    if (ent < minEnt) minEnt = ent, threshold = t;
  }
  return threshold;
}

int triangle(const H& input) {
  H data = input;
  int min = 0, max = 0, min2 = 0;
  double dmax = 0;
  for (int i = 0; i < L; ++i)
    if (data[i] > 0) { min = i; break; }
  if (min > 0) --min;  // the line starts at the empty level before the first occupied one
  for (int i = L - 1; i > 0; --i)
    if (data[i] > 0) { min2 = i; break; }
  if (min2 < L - 1) ++min2;
  for (int i = 0; i < L; ++i)
    if (data[i] > dmax) max = i, dmax = data[i];
  bool inverted = false;
  if ((max - min) < (min2 - max)) {  // the longer tail is on the right: mirror
    inverted = true;
    std::reverse(data.begin(), data.end());
    min = L - 1 - min2;
    max = L - 1 - max;
  }
  if (min == max) return min;  // ImageJ returns this unmirrored
  double nx = data[max], ny = min - max;
  double d = std::sqrt(nx * nx + ny * ny);
  nx /= d;
  ny /= d;
  d = nx * min + ny * data[min];
  int split = min;
  double splitDistance = 0;
  for (int i = min + 1; i <= max; ++i) {
    const double dist = nx * i + ny * data[i] - d;
    if (dist > splitDistance) split = i, splitDistance = dist;
  }
  --split;
  return inverted ? L - 1 - split : split;
}

int yen(const H& data) {
  const H p = normalised(data);
  H p1(L), p1sq(L), p2sq(L);
  p1[0] = p[0];
  for (int i = 1; i < L; ++i) p1[i] = p1[i - 1] + p[i];
  p1sq[0] = p[0] * p[0];
  for (int i = 1; i < L; ++i) p1sq[i] = p1sq[i - 1] + p[i] * p[i];
  p2sq[L - 1] = 0.0;
  for (int i = L - 2; i >= 0; --i) p2sq[i] = p2sq[i + 1] + p[i + 1] * p[i + 1];
  int threshold = -1;
  double maxCrit = std::numeric_limits<double>::denorm_min();  // Java Double.MIN_VALUE
  for (int t = 0; t < L; ++t) {
    const double a = p1sq[t] * p2sq[t], b = p1[t] * (1.0 - p1[t]);
    const double crit = -1.0 * (a > 0.0 ? std::log(a) : 0.0) + 2 * (b > 0.0 ? std::log(b) : 0.0);
    if (crit > maxCrit) maxCrit = crit, threshold = t;
  }
  return threshold;
}

const char* const kNames[] = {"default", "huang",  "intermodes", "isodata",      "li",
                              "maxentropy", "mean", "minerror",   "minimum",      "moments",
                              "otsu",    "percentile", "renyientropy", "shanbhag", "triangle",
                              "yen"};

}  // namespace

const std::vector<ThresholdMethod>& allThresholdMethods() {
  static const std::vector<ThresholdMethod> methods = [] {
    std::vector<ThresholdMethod> m;
    for (int i = 0; i < 16; ++i) m.push_back(static_cast<ThresholdMethod>(i));
    return m;
  }();
  return methods;
}

const char* toString(ThresholdMethod method) { return kNames[static_cast<int>(method)]; }

ThresholdMethod thresholdMethodFromString(const std::string& name) {
  std::string lower = name;
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
  for (int i = 0; i < 16; ++i)
    if (lower == kNames[i]) return static_cast<ThresholdMethod>(i);
  std::string known;
  for (int i = 0; i < 16; ++i) known += (i ? ", " : "") + std::string(kNames[i]);
  throw InputError("unknown threshold method \"" + name + "\" (known: " + known + ")");
}

int autoThreshold(const Histogram256& histogram, ThresholdMethod method) {
  H data(L);
  int occupied = 0, first = -1, second = -1;
  for (int i = 0; i < L; ++i) {
    checkInput(histogram[static_cast<std::size_t>(i)] >= 0, "histogram counts must not be negative");
    data[i] = static_cast<double>(histogram[static_cast<std::size_t>(i)]);
    if (data[i] > 0) {
      ++occupied;
      if (first < 0) first = i;
      else if (second < 0) second = i;
    }
  }
  checkInput(occupied > 0, "the histogram is empty (no pixels)");
  // ImageJ's bilevel(): one or two occupied levels.
  if (occupied == 2) return second - 1;
  if (occupied == 1) return std::max(first - 1, 0);

  int t = -1;
  switch (method) {
    case ThresholdMethod::Default: t = defaultIsoData(data); break;
    case ThresholdMethod::Huang: t = huang(data); break;
    case ThresholdMethod::Intermodes: t = intermodes(data); break;
    case ThresholdMethod::IsoData: t = isoData(data); break;
    case ThresholdMethod::Li: t = li(data); break;
    case ThresholdMethod::MaxEntropy: t = maxEntropy(data); break;
    case ThresholdMethod::Mean: t = mean(data); break;
    case ThresholdMethod::MinError: t = minErrorI(data); break;
    case ThresholdMethod::Minimum: t = minimum(data); break;
    case ThresholdMethod::Moments: t = moments(data); break;
    case ThresholdMethod::Otsu: t = otsu(data); break;
    case ThresholdMethod::Percentile: t = percentile(data); break;
    case ThresholdMethod::RenyiEntropy: t = renyiEntropy(data); break;
    case ThresholdMethod::Shanbhag: t = shanbhag(data); break;
    case ThresholdMethod::Triangle: t = triangle(data); break;
    case ThresholdMethod::Yen: t = yen(data); break;
  }
  return std::clamp(t, 0, L - 1);
}

Histogram256 channelHistogram(const cv::Mat& image, int channel) {
  checkInput(!image.empty(), "image is empty");
  checkInput(image.depth() == CV_8U,
             "image is not 8-bit per channel; thresholds need an 8-bit image (convert it first)");
  checkInput(channel >= -1 && channel <= 2, "channel must be grey, b, g or r");
  cv::Mat plane;
  if (channel < 0) {
    if (image.channels() == 1) plane = image;
    else if (image.channels() == 3) cv::cvtColor(image, plane, cv::COLOR_BGR2GRAY);
    else if (image.channels() == 4) cv::cvtColor(image, plane, cv::COLOR_BGRA2GRAY);
    else throw InputError("image has " + std::to_string(image.channels()) + " channels; need 1, 3 or 4");
  } else {
    checkInput(image.channels() >= 3, "a grey image has no b, g or r channel (use grey)");
    cv::extractChannel(image, plane, channel);
  }
  Histogram256 h{};
  for (int y = 0; y < plane.rows; ++y) {
    const std::uint8_t* p = plane.ptr<std::uint8_t>(y);
    for (int x = 0; x < plane.cols; ++x) ++h[p[x]];
  }
  return h;
}

}  // namespace vigil::segment
