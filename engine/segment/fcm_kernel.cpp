#include "fcm_kernel.h"

namespace vigil::segment::detail {

namespace {

constexpr int kLanes = Points::kLanes;
// The centre sums of a few blocks are kept in float (each lane adds kBlocksPerFlush terms,
// a relative error of ~1e-7) and then added to the double sums.
constexpr std::size_t kBlocksPerFlush = 8;

// Memberships of one point the plain way: points on a centre (d = 0) and any m. Writes
// w u_i^m into wum[i]; returns sum_i u_i^m, sum_i u_i^2 and sum_i u_i^m d_i (J_m per unit
// weight of the point).
struct LaneTerms {
  float sumUm, pc, objective;
};

LaneTerms laneMemberships(const float* d2, int c, double w, double m, float* wum) {
  const bool square = m == 2.0;
  float dmin = std::numeric_limits<float>::infinity();
  for (int i = 0; i < c; ++i) dmin = std::min(dmin, d2[i]);
  if (dmin < kZeroDistance) {  // on a centre: full membership there
    int zeros = 0;
    for (int i = 0; i < c; ++i) zeros += d2[i] < kZeroDistance;
    const double u = 1.0 / zeros;
    const double um = square ? u * u : std::pow(u, m);
    for (int i = 0; i < c; ++i) wum[i] = d2[i] < kZeroDistance ? static_cast<float>(w * um) : 0.0f;
    return {static_cast<float>(zeros * um), static_cast<float>(zeros * u * u), 0.0f};
  }
  const double e = 1.0 / (m - 1.0);
  float s = 0.0f;
  for (int i = 0; i < c; ++i) {
    wum[i] = square ? 1.0f / d2[i] : static_cast<float>(std::pow(static_cast<double>(d2[i]), -e));
    s += wum[i];
  }
  const float inv = 1.0f / s, wf = static_cast<float>(w);
  float umf = 0.0f, pcf = 0.0f;
  for (int i = 0; i < c; ++i) {
    const float u = wum[i] * inv;
    const float um = square ? u * u : static_cast<float>(std::pow(static_cast<double>(u), m));
    wum[i] = wf * um;
    umf += um;
    pcf += u * u;
  }
  // sum_i u_i^m d_i = (sum_i d_i^(-1/(m-1)))^(1-m)
  return {umf, pcf, square ? inv : static_cast<float>(std::pow(static_cast<double>(s), 1.0 - m))};
}

}  // namespace

// kLanes points at a time in GCC/Clang vector types (one AVX register or two SSE2 ones):
// every operation is lane by lane and the sums run per lane until the end, so the result
// does not depend on the vector width (AVX2 where the machine has it). m = 2 (u_i =
// d_i^-1 / sum_j d_j^-1) has its own branch-free path; blocks with a point on a centre and
// other m go point by point.
// (Only float-aligned: the point arrays and std::vector give no more, and SSE2 and AVX
// code would disagree on the alignment of a 32-byte type.)
typedef float Lanes __attribute__((vector_size(4 * kLanes), aligned(4), may_alias));

#if defined(__GNUC__) && defined(__x86_64__) && defined(__GLIBC__)  // (target_clones needs ifunc)
__attribute__((target_clones("avx2", "default")))
#endif
void fcmPass(const Points& p, const std::vector<cv::Vec3d>& centres, double m, Accumulator& acc) {
  const int c = static_cast<int>(centres.size());
  const auto cs = static_cast<std::size_t>(c);
  // Per cluster: d2, then w u^m; float sums of the last blocks; double sums of the rest;
  // then one lane's d2 and w u^m for the point-by-point path (sized by c: no fixed bound).
  acc.scratch.assign(6 * cs * kLanes + 2 * cs, 0.0f);
  Lanes* __restrict d2 = reinterpret_cast<Lanes*>(acc.scratch.data());
  Lanes* __restrict wum = d2 + cs;
  Lanes* __restrict fb = wum + cs;
  Lanes* __restrict fg = fb + cs;
  Lanes* __restrict fr = fg + cs;
  Lanes* __restrict fd = fr + cs;
  float* const d2l = acc.scratch.data() + 6 * cs * kLanes;
  float* const wuml = d2l + cs;
  const Lanes zero = {};
  acc.sums.assign((4 * cs + 2) * kLanes, 0.0);
  double* __restrict nb = acc.sums.data();  // [cluster][lane]
  double* __restrict ng = nb + cs * kLanes;
  double* __restrict nr = ng + cs * kLanes;
  double* __restrict den = nr + cs * kLanes;
  double* __restrict objective = den + cs * kLanes;  // [lane]
  double* __restrict pcSum = objective + kLanes;
  std::vector<float> cb(cs), cg(cs), cr(cs);
  for (std::size_t i = 0; i < cs; ++i)
    cb[i] = static_cast<float>(centres[i][0]), cg[i] = static_cast<float>(centres[i][1]),
    cr[i] = static_cast<float>(centres[i][2]);
  const bool square = m == 2.0;
  const std::size_t padded = p.b.size();
  for (std::size_t k0 = 0; k0 < padded; k0 += kLanes) {
    const Lanes xb = *reinterpret_cast<const Lanes*>(p.b.data() + k0);
    const Lanes xg = *reinterpret_cast<const Lanes*>(p.g.data() + k0);
    const Lanes xr = *reinterpret_cast<const Lanes*>(p.r.data() + k0);
    const double* w = p.w.data() + k0;
    Lanes dmin = zero + std::numeric_limits<float>::infinity();
    for (std::size_t i = 0; i < cs; ++i) {
      const Lanes db = xb - cb[i], dg = xg - cg[i], dr = xr - cr[i];
      d2[i] = db * db + dg * dg + dr * dr;
      dmin = d2[i] < dmin ? d2[i] : dmin;
    }
    bool onCentre = false;
    for (int l = 0; l < kLanes; ++l) onCentre |= dmin[l] < kZeroDistance;
    Lanes sumUm, pc, own;
    if (square && !onCentre) {
      Lanes s = zero, wf;
      for (int l = 0; l < kLanes; ++l) wf[l] = static_cast<float>(w[l]);
      for (std::size_t i = 0; i < cs; ++i) wum[i] = 1.0f / d2[i], s += wum[i];
      own = 1.0f / s;
      sumUm = zero;
      for (std::size_t i = 0; i < cs; ++i) {
        const Lanes u = wum[i] * own;
        wum[i] = wf * (u * u);
        sumUm += u * u;
      }
      pc = sumUm;
    } else {
      for (int l = 0; l < kLanes; ++l) {
        for (std::size_t i = 0; i < cs; ++i) d2l[i] = d2[i][l];
        const LaneTerms t = laneMemberships(d2l, c, w[l], m, wuml);
        for (std::size_t i = 0; i < cs; ++i) wum[i][l] = wuml[i];
        sumUm[l] = t.sumUm, pc[l] = t.pc, own[l] = t.objective;
      }
    }
    for (std::size_t i = 0; i < cs; ++i) {
      fb[i] += wum[i] * xb, fg[i] += wum[i] * xg, fr[i] += wum[i] * xr, fd[i] += wum[i];
    }
    if ((k0 / kLanes) % kBlocksPerFlush == kBlocksPerFlush - 1 || k0 + kLanes == padded) {
      for (std::size_t i = 0; i < cs; ++i) {
        for (int l = 0; l < kLanes; ++l) {
          const std::size_t j = i * kLanes + static_cast<std::size_t>(l);
          nb[j] += fb[i][l], ng[j] += fg[i][l], nr[j] += fr[i][l], den[j] += fd[i][l];
        }
        fb[i] = zero, fg[i] = zero, fr[i] = zero, fd[i] = zero;
      }
    }
    const double* scatter = p.scatter.data() + k0;
    for (int l = 0; l < kLanes; ++l) {
      objective[l] += w[l] * own[l] + scatter[l] * sumUm[l];
      pcSum[l] += w[l] * pc[l];
    }
  }
  acc.objective = 0.0, acc.pcSum = 0.0;
  for (std::size_t i = 0; i < cs; ++i) {
    cv::Vec3d num(0, 0, 0);
    double d = 0.0;
    for (int l = 0; l < kLanes; ++l) {
      num += cv::Vec3d(nb[i * kLanes + l], ng[i * kLanes + l], nr[i * kLanes + l]);
      d += den[i * kLanes + l];
    }
    acc.num[i] = num;
    acc.den[i] = d;
  }
  for (int l = 0; l < kLanes; ++l) acc.objective += objective[l], acc.pcSum += pcSum[l];
}

#if defined(__GNUC__) && defined(__x86_64__) && defined(__GLIBC__)  // (target_clones needs ifunc)
__attribute__((target_clones("avx2", "default")))
#endif
double nearestPotential(const Points& p, const double* __restrict d2, const cv::Vec3d& c, double* __restrict out) {
  const double cb = c[0], cg = c[1], cr = c[2];
  const float* __restrict b = p.b.data();
  const float* __restrict g = p.g.data();
  const float* __restrict r = p.r.data();
  const double* __restrict w = p.w.data();
  double part[kLanes] = {};
  for (std::size_t k0 = 0; k0 < p.b.size(); k0 += kLanes)
    for (std::size_t l = 0; l < kLanes; ++l) {
      const std::size_t k = k0 + l;
      const double db = b[k] - cb, dg = g[k] - cg, dr = r[k] - cr;
      const double e = db * db + dg * dg + dr * dr;
      const double d = e < d2[k] ? e : d2[k];
      out[k] = d;
      part[l] += w[k] * d;
    }
  double sum = 0.0;
  for (int l = 0; l < kLanes; ++l) sum += part[l];
  return sum;
}

#if defined(__GNUC__) && defined(__x86_64__) && defined(__GLIBC__)  // (target_clones needs ifunc)
__attribute__((target_clones("avx2", "default")))
#endif
void nearestCentres(const Points& p, const std::vector<cv::Vec3d>& centres, int* out) {
  typedef float Floats4 __attribute__((vector_size(16), aligned(4), may_alias));
  typedef double Doubles4 __attribute__((vector_size(32), aligned(8), may_alias));
  for (std::size_t k = 0; k < p.b.size(); k += 4) {
    const Doubles4 xb = __builtin_convertvector(*reinterpret_cast<const Floats4*>(p.b.data() + k), Doubles4);
    const Doubles4 xg = __builtin_convertvector(*reinterpret_cast<const Floats4*>(p.g.data() + k), Doubles4);
    const Doubles4 xr = __builtin_convertvector(*reinterpret_cast<const Floats4*>(p.r.data() + k), Doubles4);
    Doubles4 first = Doubles4{} + std::numeric_limits<double>::infinity(), arg = {};
    for (std::size_t i = 0; i < centres.size(); ++i) {
      const Doubles4 db = xb - centres[i][0], dg = xg - centres[i][1], dr = xr - centres[i][2];
      const Doubles4 d = db * db + dg * dg + dr * dr;
      const auto nearer = d < first;
      arg = nearer ? Doubles4{} + static_cast<double>(i) : arg;
      first = nearer ? d : first;
    }
    for (int l = 0; l < 4; ++l) out[k + static_cast<std::size_t>(l)] = static_cast<int>(arg[l]);
  }
}

}  // namespace vigil::segment::detail
