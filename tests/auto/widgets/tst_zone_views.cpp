// The danger-zone views: the zone overlay fills a zone amber while clear and red while
// occupied (on a grey frame, at zoom 1 and zoomed, and for zones given at another frame
// size), names of zones meeting at one vertex stacked; the alarm list shows its state in
// words and the entries newest first, capped.
#include "qt_test_application.h"
#include "vigil/widgets/camera/camera_view.h"
#include "vigil/widgets/overlays/vp_overlay.h"
#include "vigil/widgets/alarms/zone_alarm_list.h"
#include "vigil/widgets/overlays/zone_overlay.h"

#include <gtest/gtest.h>

#include <QApplication>
#include <QLocale>

#include <cmath>

namespace {

using vigil::widgets::CameraView;
using vigil::widgets::ZoneAlarmList;
using vigil::widgets::ZoneDrawing;
using vigil::widgets::ZoneOverlay;

class ZoneViewsTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    vigil::test::ensureApplication();
    QLocale::setDefault(QLocale(QLocale::English, QLocale::UnitedKingdom));
  }
};

QImage greyFrame() {
  QImage image(640, 480, QImage::Format_RGB32);
  image.fill(QColor(128, 128, 128));
  return image;
}

ZoneDrawing square(bool occupied, QSize frame = QSize(640, 480), double scale = 1.0) {
  ZoneDrawing d;
  d.frameSize = frame;
  d.polygons = {QPolygonF({QPointF(100, 100), QPointF(300, 100), QPointF(300, 300), QPointF(100, 300)}) };
  for (QPointF& p : d.polygons[0]) p *= scale;
  d.names = {QStringLiteral("band")};
  d.occupied = {occupied};
  return d;
}

// The pixel at image point (x, y) of the view as drawn.
QRgb at(CameraView& view, double x, double y) {
  const QImage shot = view.grab().toImage();
  return shot.pixel(view.imageToWidget(QPointF(x, y)).toPoint());
}

TEST_F(ZoneViewsTest, AZoneTurnsRedWhileOccupied) {
  CameraView view;
  view.resize(640, 480);
  view.setImage(greyFrame());
  ZoneOverlay overlay;
  view.addOverlay(&overlay);
  EXPECT_FALSE(overlay.hasContent());
  overlay.setDrawing(square(false));
  EXPECT_TRUE(overlay.hasContent());
  const QRgb clear = at(view, 200, 220);
  EXPECT_GT(qRed(clear), qBlue(clear) + 20) << "amber tint";
  EXPECT_GT(qGreen(clear), qBlue(clear) + 10) << "amber, not red";
  const QRgb outside = at(view, 400, 400);
  EXPECT_EQ(qRed(outside), qBlue(outside)) << "no tint outside the zone";

  overlay.setDrawing(square(true));
  const QRgb red = at(view, 200, 220);
  EXPECT_GT(qRed(red), qGreen(red) + 40);
  EXPECT_GT(qRed(red), qBlue(red) + 40);

  // Zoomed in about the centre: the zone follows the picture.
  view.setZoom(2.0);
  const QRgb zoomed = at(view, 290, 290);
  EXPECT_GT(qRed(zoomed), qGreen(zoomed) + 40);
  EXPECT_EQ(qRed(at(view, 310, 310)), qBlue(at(view, 310, 310)));

  // Hidden: nothing drawn.
  overlay.setVisible(false);
  const QRgb hidden = at(view, 200, 220);
  EXPECT_EQ(qRed(hidden), qBlue(hidden));
}

TEST_F(ZoneViewsTest, ZonesOfAnotherFrameSizeAreScaledToThePicture) {
  CameraView view;
  view.resize(640, 480);
  view.setImage(greyFrame());
  ZoneOverlay overlay;
  view.addOverlay(&overlay);
  overlay.setDrawing(square(true, QSize(320, 240), 0.5));  // the same square, half size
  const QRgb inside = at(view, 200, 220);
  EXPECT_GT(qRed(inside), qBlue(inside) + 40);
  EXPECT_EQ(qRed(at(view, 320, 320)), qBlue(at(view, 320, 320)));
}

// Two zones of one band meet at the vanishing point: their names must not overlap there.
TEST_F(ZoneViewsTest, NamesOfZonesMeetingAtOneVertexAreStacked) {
  const QRectF a(300, 80, 90, 16), b(300, 80, 70, 16), apart(10, 10, 50, 16);
  const QList<QRectF> boxes = ZoneOverlay::stackLabels({a, b, apart, b});
  ASSERT_EQ(boxes.size(), 4);
  EXPECT_EQ(boxes[0], a) << "the first name stays where it wants to be";
  EXPECT_EQ(boxes[2], apart) << "a name clear of the others is not moved";
  for (int i = 0; i < boxes.size(); ++i)
    for (int j = i + 1; j < boxes.size(); ++j)
      EXPECT_FALSE(boxes[i].intersects(boxes[j])) << i << " overlaps " << j;
  EXPECT_DOUBLE_EQ(boxes[1].left(), 300.0) << "stacked straight below, not sideways";
  EXPECT_GT(boxes[3].top(), boxes[1].top()) << "the third name at the vertex goes below the second";
  EXPECT_LT(boxes[3].top(), 80 + 3 * 20.0) << "stacked tightly";
}

// The VP overlay draws its lines into a cached layer: the layer must follow a new result
// and a new zoom.
TEST_F(ZoneViewsTest, TheVpLayerFollowsTheResultAndTheZoom) {
  CameraView view;
  view.resize(640, 480);
  view.setImage(greyFrame());
  vigil::widgets::VpOverlay overlay;
  view.addOverlay(&overlay);
  auto lineAt = [](double y) {
    vigil::VpResult r;
    r.width = 640;
    r.height = 480;
    r.lines.push_back({0.0, y, 639.0, y, 0});
    return r;
  };
  auto reddish = [](QRgb c) { return qRed(c) > qGreen(c) + 40 && qRed(c) > qBlue(c) + 40; };
  // The widget pixel whose area holds the image point (the line runs along a pixel centre).
  auto at = [&view](double x, double y) {
    const QPointF w = view.imageToWidget(QPointF(x, y));
    return view.grab().toImage().pixel(int(std::floor(w.x())), int(std::floor(w.y())));
  };
  overlay.setResult(lineAt(100));
  EXPECT_TRUE(reddish(at(200, 100.5)));
  EXPECT_FALSE(reddish(at(200, 300.5)));
  overlay.setResult(lineAt(300));
  EXPECT_FALSE(reddish(at(200, 100.5)));
  EXPECT_TRUE(reddish(at(200, 300.5)));
  view.setZoom(1.5);
  EXPECT_TRUE(reddish(at(200, 300.5)));
  EXPECT_FALSE(reddish(at(200, 280.5)));
  overlay.clear();
  EXPECT_FALSE(reddish(at(200, 300.5)));
}

TEST_F(ZoneViewsTest, TheAlarmListShowsItsStateAndTheNewestEntryFirst) {
  ZoneAlarmList list;
  EXPECT_EQ(list.state(), ZoneAlarmList::State::NoZones);
  EXPECT_FALSE(list.statusText().isEmpty());
  list.setState(ZoneAlarmList::State::Learning);
  EXPECT_TRUE(list.statusText().contains(QLatin1String("learning")));
  list.setState(ZoneAlarmList::State::Clear);
  EXPECT_EQ(list.statusText(), QStringLiteral("Zones clear"));
  list.setState(ZoneAlarmList::State::Alarm, {QStringLiteral("yellow band")});
  EXPECT_TRUE(list.statusText().contains(QLatin1String("ALARM")));
  EXPECT_TRUE(list.statusText().contains(QLatin1String("yellow band")));

  const QDateTime t(QDate(2026, 12, 16), QTime(21, 5, 7));
  list.addEntry(t, QStringLiteral("yellow band"), true, 3);
  list.addEntry(t.addSecs(4), QStringLiteral("yellow band"), false, 3);
  ASSERT_EQ(list.entryCount(), 2);
  EXPECT_EQ(list.entryText(0), QStringLiteral("21:05:11  yellow band: person 3 left"));
  EXPECT_EQ(list.entryText(1), QStringLiteral("21:05:07  yellow band: person 3 entered"));
  for (int i = 0; i < ZoneAlarmList::kMaxEntries + 10; ++i)
    list.addEntry(t.addSecs(10 + i), QStringLiteral("z"), true, i);
  EXPECT_EQ(list.entryCount(), ZoneAlarmList::kMaxEntries);
  EXPECT_TRUE(list.entryText(0).contains(QStringLiteral("person %1 ").arg(ZoneAlarmList::kMaxEntries + 9)));
  list.clearEntries();
  EXPECT_EQ(list.entryCount(), 0);
}

}  // namespace
