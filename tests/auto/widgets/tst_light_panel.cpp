// LightPanel: one row per light, buttons that show the confirmed state only and ask for the
// opposite one, an "All off" request.
#include "qt_test_application.h"
#include "vigil/widgets/station/light_panel.h"

#include <gtest/gtest.h>

#include <QApplication>
#include <QPushButton>
#include <QSignalSpy>
#include <QTest>

namespace {

using vigil::widgets::LightPanel;

class LightPanelTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { vigil::test::ensureApplication(); }
};

TEST_F(LightPanelTest, StartsWithoutLights) {
  LightPanel panel;
  EXPECT_EQ(panel.lightCount(), 0);
  EXPECT_EQ(panel.toggleButton(1), nullptr);
  EXPECT_FALSE(panel.allOffButton()->isEnabled());
}

TEST_F(LightPanelTest, ShowsTheStatesItIsGiven) {
  LightPanel panel;
  panel.setStates({false, true});
  ASSERT_EQ(panel.lightCount(), 2);
  ASSERT_NE(panel.toggleButton(1), nullptr);
  ASSERT_NE(panel.toggleButton(2), nullptr);
  EXPECT_EQ(panel.toggleButton(3), nullptr);
  EXPECT_FALSE(panel.toggleButton(1)->isChecked());
  EXPECT_TRUE(panel.toggleButton(2)->isChecked());
  EXPECT_TRUE(panel.toggleButton(1)->text().contains(QLatin1String("off")));
  EXPECT_TRUE(panel.toggleButton(2)->text().contains(QLatin1String("on")));
  EXPECT_TRUE(panel.allOffButton()->isEnabled());

  panel.setStates({true, true, false});  // a different rig: rows rebuilt
  ASSERT_EQ(panel.lightCount(), 3);
  EXPECT_TRUE(panel.toggleButton(1)->isChecked());
  EXPECT_FALSE(panel.toggleButton(3)->isChecked());
}

TEST_F(LightPanelTest, AClickAsksForTheOppositeStateAndWaitsForTheDevice) {
  LightPanel panel;
  panel.setStates({false, true});
  QSignalSpy toggles(&panel, &LightPanel::toggleRequested);

  QTest::mouseClick(panel.toggleButton(1), Qt::LeftButton);
  ASSERT_EQ(toggles.count(), 1);
  EXPECT_EQ(toggles.at(0).at(0).toInt(), 1);
  EXPECT_TRUE(toggles.at(0).at(1).toBool());
  // Not confirmed yet: the button still shows "off".
  EXPECT_FALSE(panel.toggleButton(1)->isChecked());

  panel.setStates({true, true});  // the device confirms
  EXPECT_TRUE(panel.toggleButton(1)->isChecked());

  QTest::mouseClick(panel.toggleButton(2), Qt::LeftButton);
  ASSERT_EQ(toggles.count(), 2);
  EXPECT_EQ(toggles.at(1).at(0).toInt(), 2);
  EXPECT_FALSE(toggles.at(1).at(1).toBool());
}

TEST_F(LightPanelTest, AllOffIsARequest) {
  LightPanel panel;
  panel.setStates({true, true});
  QSignalSpy allOff(&panel, &LightPanel::allOffRequested);
  QTest::mouseClick(panel.allOffButton(), Qt::LeftButton);
  EXPECT_EQ(allOff.count(), 1);
  EXPECT_TRUE(panel.toggleButton(1)->isChecked());  // until the device says otherwise
}

}  // namespace
