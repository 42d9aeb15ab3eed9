#include "analysis/analysis_cloud_dock.h"

#ifdef VIGIL_HAVE_CLOUD_VIEW
#include "vigil/widgets/depth/cloud_view_3d.h"
#endif

#include <QDockWidget>
#include <QLabel>
#include <QLocale>
#include <QMainWindow>
#include <QVBoxLayout>

namespace vigil::gui {

AnalysisCloudDock::AnalysisCloudDock(QMainWindow* window) : QObject(window) {
  dock_ = new QDockWidget(window);
  dock_->setObjectName(QStringLiteral("analysis3dDock"));
  auto* body = new QWidget(dock_);
  auto* layout = new QVBoxLayout(body);
  layout->setContentsMargins(4, 4, 4, 4);
  source_ = new QLabel(body);
  source_->setWordWrap(true);
  layout->addWidget(source_);
#ifdef VIGIL_HAVE_CLOUD_VIEW
  view_ = new widgets::CloudView3D(body);
  view_->setMinimumSize(80, 60);  // the bottom row shares the width with two map docks
  layout->addWidget(view_, 1);
#else
  layout->addStretch(1);
#endif
  dock_->setWidget(body);
  retranslate();
}

QString AnalysisCloudDock::sourceText() const { return source_->text(); }

void AnalysisCloudDock::showResult(const AnalysisResult& result) {
  cloud_ = analysisCloud(result);
#ifdef VIGIL_HAVE_CLOUD_VIEW
  if (view_) {
    view_->setScene(cloud_.scene);
    // As the camera sees the region, turned a little so that the needles (towards the camera)
    // show their lengths.
    view_->setViewpoint(widgets::CloudViewpoint::AlongCamera);
    view_->rotate(30.0, 20.0);
  }
#endif
  updateText();
}

void AnalysisCloudDock::clear() {
  cloud_ = AnalysisCloud{};
#ifdef VIGIL_HAVE_CLOUD_VIEW
  if (view_) view_->setScene(cloud_.scene);
#endif
  updateText();
}

void AnalysisCloudDock::retranslate() {
  dock_->setWindowTitle(tr("3D view"));
  dock_->toggleViewAction()->setText(tr("&3D view panel"));
  updateText();
}

void AnalysisCloudDock::updateText() {
  const QLocale locale;
  QString text;
  switch (cloud_.source) {
    case AnalysisPointsSource::None:
      text = tr("Analyse a region (Illuminate and analyse) to see its points and normals in 3D.");
      break;
    case AnalysisPointsSource::Depth:
      text = tr("Points from the depth sensor (%n reading(s), item at %1 m); needles: the photometric normals.", "",
                static_cast<int>(cloud_.scene.points.size()))
                 .arg(locale.toString(cloud_.distanceM, 'f', 2));
      break;
    case AnalysisPointsSource::Plane:
      text = tr("No depth: the region drawn on a plane facing the camera at %1 m (the analysis' distance); needles: "
                "the photometric normals.")
                 .arg(locale.toString(cloud_.distanceM, 'f', 2));
      break;
  }
#ifndef VIGIL_HAVE_CLOUD_VIEW
  text += QLatin1Char('\n') + tr("This build has no 3D view (built without VTK).");
#endif
  source_->setText(text);
}

}  // namespace vigil::gui
