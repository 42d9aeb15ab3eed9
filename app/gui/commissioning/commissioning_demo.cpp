#include "commissioning_demo.h"

#include "commissioning_window.h"
#include "vp_check.h"
#include "zone_editor.h"
#include "vigil/hw/sim/render_set.h"
#include "vigil/zones/zone.h"
#include "vigil/widgets/commissioning/line_tool.h"
#include "vigil/widgets/commissioning/polygon_tool.h"

#include <QApplication>
#include <QListWidget>
#include <QPolygonF>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QTimer>

#include <cstdio>

namespace vigil::gui {

namespace {

void printError(const QString& text) {
  std::fprintf(stderr, "vigil: %s\n", text.simplified().toLocal8Bit().constData());
}

// Drags a line on the VP check's tool as a technician's mouse would (engine pixels in).
void dragLine(VpCheck& check, QPointF from, QPointF to) {
  widgets::CameraToolEvent e;
  e.button = Qt::LeftButton;
  e.buttons = Qt::LeftButton;
  e.imagePos = from + QPointF(0.5, 0.5);
  e.widgetPos = e.imagePos;
  check.lineTool()->mousePress(e);
  e.imagePos = to + QPointF(0.5, 0.5);
  e.widgetPos = e.imagePos;
  check.lineTool()->mouseRelease(e);
}

}  // namespace

int runCommissioningDemo(const QString& screenshotPath, int timeoutSeconds) {
  QTemporaryDir dir;
  if (!dir.isValid()) {
    printError(QApplication::translate("main", "cannot create a temporary folder: %1").arg(dir.errorString()));
    return 1;
  }
  sim::SceneOptions scene;
  scene.kind = sim::SceneKind::Station;
  scene.seed = 2;
  const sim::RenderedSet set = sim::renderSet(scene);

  CommissioningWindow window;
  window.setCamera(QStringLiteral("sim-station-1"), dir.filePath(QStringLiteral("zones.json")),
                   dir.filePath(QStringLiteral("vp-checks.jsonl")));
  window.setTechnician(QStringLiteral("tech"));
  window.resize(1900, 1040);
  ZoneEditor& zones = *window.zoneEditor();
  VpCheck& vps = *window.vpCheck();
  zones.setPicture(set.ambient);
  vps.setPicture(set.ambient);

  // The band outlined as the technician clicks its corners.
  std::vector<cv::Point2d> quad;
  for (const Eigen::Vector2d& p : sim::bandInImage(set.sim, 0.0)) quad.emplace_back(p.x(), p.y());
  QPolygonF band;
  for (const cv::Point2d& p : zones::clipToImage(quad, set.ambient.size())) band << QPointF(p.x, p.y);
  if (band.size() >= 3) {
    zones.startOutline();
    for (const QPointF& p : band) {
      widgets::CameraToolEvent e;
      e.button = Qt::LeftButton;
      e.imagePos = p;
      e.widgetPos = p * 4.0;  // far apart: no early close on the first corner
      zones.polygonTool()->mousePress(e);
    }
    zones.polygonTool()->finish();
    zones.renameSelectedZone(QApplication::translate("main", "platform edge"));
  }

  int code = 0;
  bool clustersDone = false, vpsDone = false;
  auto finish = [&] {
    if (!clustersDone || !vpsDone) return;
    if (screenshotPath.isEmpty()) return;
    window.tabs()->setCurrentWidget(window.zoneEditor());
    QTimer::singleShot(500, &window, [&] {
      if (!window.grab().save(screenshotPath, "PNG")) {
        printError(QApplication::translate("main", "cannot write the screenshot %1").arg(screenshotPath));
        code = 2;
      }
      QApplication::exit(code);
    });
  };
  QObject::connect(&zones, &ZoneEditor::clustersReady, &window, [&] {
    // The technician picks the yellow cluster (high red and green, low blue in BGR).
    const auto& c = zones.clusters().centres;
    int yellow = -1;
    double best = -1e9;
    for (size_t i = 0; i < c.size(); ++i) {
      const double score = (c[i][2] + c[i][1]) / 2.0 - c[i][0];
      if (score > best) best = score, yellow = static_cast<int>(i);
    }
    if (yellow >= 0) {
      zones.zoneList()->setCurrentRow(0);
      zones.clusterList()->setCurrentRow(yellow);
      zones.addClusterZone();
    }
    clustersDone = true;
    finish();
  });
  QObject::connect(&vps, &VpCheck::detectionReady, &window, [&] {
    for (const auto& v : set.truth["vps"]) {
      if (v["label"] != "tracks" || v["w"].get<double>() != 1.0) continue;
      const QPointF vp(v["x"].get<double>(), v["y"].get<double>());
      for (double x0 : {0.2 * scene.width, 0.8 * scene.width}) {
        const QPointF a(x0, scene.height - 10.0);
        dragLine(vps, a, a + (vp - a) * 0.6);
      }
    }
    vpsDone = true;
    finish();
  });
  QTimer timeout;
  timeout.setSingleShot(true);
  QObject::connect(&timeout, &QTimer::timeout, [&code, timeoutSeconds] {
    printError(QApplication::translate("main", "the commissioning screen was not ready within %1 s").arg(timeoutSeconds));
    code = 1;
    QApplication::exit(1);
  });
  if (!screenshotPath.isEmpty()) timeout.start(timeoutSeconds * 1000);
  window.show();
  zones.clusterColours();
  vps.detect();
  const int result = QApplication::exec();
  return code != 0 ? code : result;
}

}  // namespace vigil::gui
