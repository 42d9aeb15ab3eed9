// StationPanel: dashes until connected, then the station's facts.
#include "qt_test_application.h"
#include "vigil/widgets/station/station_panel.h"

#include <gtest/gtest.h>

#include <QApplication>
#include <QLocale>

namespace {

using vigil::widgets::StationInfo;
using vigil::widgets::StationPanel;

class StationPanelTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    vigil::test::ensureApplication();
    QLocale::setDefault(QLocale(QLocale::English, QLocale::UnitedKingdom));
  }
};

TEST_F(StationPanelTest, DashesUntilConnected) {
  StationPanel panel;
  EXPECT_FALSE(panel.isConnected());
  for (const char* key : {"source", "scene", "seed", "size", "fps", "lights"})
    EXPECT_EQ(panel.fieldText(QString::fromLatin1(key)), QStringLiteral("—")) << key;
}

TEST_F(StationPanelTest, ShowsTheStation) {
  StationPanel panel;
  StationInfo info;
  info.sourceName = QStringLiteral("simulated station");
  info.scene = QStringLiteral("station");
  info.seed = 4242;
  info.frameSize = QSize(640, 480);
  info.nominalFps = 15.0;
  info.lightCount = 2;
  panel.setInfo(info);
  EXPECT_TRUE(panel.isConnected());
  EXPECT_EQ(panel.fieldText(QStringLiteral("source")), QStringLiteral("simulated station"));
  EXPECT_EQ(panel.fieldText(QStringLiteral("scene")), QStringLiteral("station"));
  EXPECT_EQ(panel.fieldText(QStringLiteral("seed")), QStringLiteral("4242"));
  EXPECT_EQ(panel.fieldText(QStringLiteral("size")), QStringLiteral("640 × 480 px"));
  EXPECT_EQ(panel.fieldText(QStringLiteral("fps")), QStringLiteral("15.0 fps (nominal)"));
  EXPECT_EQ(panel.fieldText(QStringLiteral("lights")), QStringLiteral("2"));

  panel.clearInfo();
  EXPECT_EQ(panel.fieldText(QStringLiteral("seed")), QStringLiteral("—"));
}

TEST_F(StationPanelTest, ARealCameraHasNoSceneOrSeed) {
  StationPanel panel;
  StationInfo info;
  info.sourceName = QStringLiteral("/dev/video0");
  info.seed = 7;
  panel.setInfo(info);
  EXPECT_EQ(panel.fieldText(QStringLiteral("scene")), QStringLiteral("—"));
  EXPECT_EQ(panel.fieldText(QStringLiteral("seed")), QStringLiteral("—"));
  EXPECT_EQ(panel.fieldText(QStringLiteral("size")), QStringLiteral("—"));
}

}  // namespace
