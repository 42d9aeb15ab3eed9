// CameraHealthTable and the tile's health line: a row per camera with its state, rate,
// dropped frames, last frame's age, reconnections and outages (times in the tooltip); an
// offline camera reads "offline since 12:03:10" in red, on the tile too.
#include "qt_test_application.h"
#include "vigil/widgets/health/camera_health_table.h"

#include <gtest/gtest.h>

#include <QDateTime>

namespace {

using vigil::hw::CameraHealth;
using vigil::hw::WallClock;
using vigil::widgets::CameraHealthTable;

WallClock::time_point localTime(int h, int m, int s) {
  const QDateTime t(QDate(2026, 12, 20), QTime(h, m, s), Qt::LocalTime);
  return WallClock::time_point(std::chrono::milliseconds(t.toMSecsSinceEpoch()));
}

TEST(CameraHealthTableTest, RowsShowEachCamerasHealth) {
  vigil::test::ensureApplication();
  CameraHealth live;
  live.camera = "platform 1";
  live.online = true;
  live.fps = 14.96;
  live.frames = 900;
  live.dropped = 3;
  live.lastFrameAgeMs = 40;
  live.reconnects = 1;
  live.outages.push_back({localTime(11, 58, 2), localTime(11, 58, 5)});
  CameraHealth dark;
  dark.camera = "rtsp://10.0.0.7/cam";
  dark.offlineSince = localTime(12, 3, 10);
  dark.lastFrameAgeMs = 12500;
  dark.lastError = "stream lost";
  dark.outages.push_back({localTime(12, 3, 10), std::nullopt});
  CameraHealth fresh;
  fresh.camera = "usb 0";

  CameraHealthTable table;
  table.showHealth({live, dark, fresh});
  ASSERT_EQ(table.rowCount(), 3);
  EXPECT_EQ(table.item(0, CameraHealthTable::Camera)->text(), QStringLiteral("platform 1"));
  EXPECT_EQ(table.item(0, CameraHealthTable::State)->text(), QStringLiteral("online"));
  EXPECT_EQ(table.item(0, CameraHealthTable::Fps)->text(), QStringLiteral("15.0"));
  EXPECT_EQ(table.item(0, CameraHealthTable::Dropped)->text(), QStringLiteral("3"));
  EXPECT_EQ(table.item(0, CameraHealthTable::LastFrame)->text(), QStringLiteral("0.0 s ago"));
  EXPECT_EQ(table.item(0, CameraHealthTable::Reconnects)->text(), QStringLiteral("1"));
  EXPECT_EQ(table.item(0, CameraHealthTable::Outages)->toolTip(), QStringLiteral("11:58:02 – 11:58:05"));

  EXPECT_EQ(table.item(1, CameraHealthTable::State)->text(), QStringLiteral("offline since 12:03:10"));
  EXPECT_EQ(table.item(1, CameraHealthTable::State)->toolTip(), QStringLiteral("stream lost"));
  EXPECT_NE(table.item(1, CameraHealthTable::State)->foreground().color(),
            table.item(0, CameraHealthTable::State)->foreground().color());
  EXPECT_EQ(table.item(1, CameraHealthTable::Fps)->text(), QStringLiteral("—"));
  EXPECT_EQ(table.item(1, CameraHealthTable::LastFrame)->text(), QStringLiteral("12.5 s ago"));
  EXPECT_EQ(table.item(1, CameraHealthTable::Outages)->toolTip(), QStringLiteral("12:03:10 – still out"));
  EXPECT_EQ(table.item(2, CameraHealthTable::LastFrame)->text(), QStringLiteral("none yet"));

  table.showHealth({dark});
  EXPECT_EQ(table.rowCount(), 1) << "a poll replaces the rows";
}

TEST(CameraHealthTableTest, TileLineSaysOfflineSince) {
  vigil::test::ensureApplication();
  CameraHealth h;
  h.camera = "platform 2";
  EXPECT_EQ(vigil::widgets::tileHealth(h).text, QStringLiteral("connecting…"));
  h.online = true;
  h.fps = 15.0;
  EXPECT_EQ(vigil::widgets::tileHealth(h).text, QStringLiteral("OK · 15.0 fps"));
  EXPECT_TRUE(vigil::widgets::tileHealth(h).healthy);
  h.online = false;
  h.offlineSince = localTime(12, 3, 10);
  EXPECT_EQ(vigil::widgets::tileHealth(h).text, QStringLiteral("offline since 12:03:10"));
  EXPECT_FALSE(vigil::widgets::tileHealth(h).healthy);
}

}  // namespace
