#pragma once
// Live normal maps: while the capture worker cycles the lights, every new frame completes a
// fresh set (the latest ambient frame and the latest frame under each light) and this
// worker, in its own thread, solves it with the engine's photometric stereo and sends the
// maps inside the region to the GUI. It keeps only the newest set waiting: when the solve
// is slower than the camera, older sets are dropped, never queued. At most
// kMaxMapsInFlight maps wait in the GUI's queue (acknowledge() frees one), so a busy GUI
// is never flooded.

#include "station/capture_worker.h"
#include "vigil/photometric/normal_map.h"

#include <QMetaType>
#include <QMutex>
#include <QObject>
#include <QRect>

#include <atomic>
#include <optional>

namespace vigil::gui {

struct LiveMap {
  QRect roi;              // image pixels the maps cover
  vigil::NormalMap map;   // roi-sized
  double solveMs = 0;     // the solve (a crop around the region)
  quint64 serial = 0;     // of the set solved
  QSize frameSize;
};

class LiveMapsWorker : public QObject {
  Q_OBJECT

 public:
  static constexpr int kMaxMapsInFlight = 2;

  explicit LiveMapsWorker(QObject* parent = nullptr);

  // Thread-safe. The set replaces any set still waiting.
  void submit(const CapturedSet& set, quint64 serial);
  // Thread-safe. An empty region stops the maps (a set submitted meanwhile is dropped).
  void setRoi(const QRect& roi);
  // Thread-safe: the GUI has shown (or dropped) one map sent by mapReady().
  void acknowledge();

  // Sets dropped because a newer one replaced them or the GUI was busy.
  quint64 dropped() const { return dropped_.load(); }

 signals:
  void mapReady(const vigil::gui::LiveMap& map);
  // The set could not be solved (bad light geometry, for instance); once per kind of
  // message, not per frame.
  void failed(const QString& message);

 private:
  void process();

  QMutex mutex_;
  std::optional<CapturedSet> pending_;
  quint64 pendingSerial_ = 0;
  bool scheduled_ = false;
  QRect roi_;
  std::atomic<int> inFlight_{0};
  std::atomic<quint64> dropped_{0};
  QString lastError_;
};

}  // namespace vigil::gui

Q_DECLARE_METATYPE(vigil::gui::LiveMap)
