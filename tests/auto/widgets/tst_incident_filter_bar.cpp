// IncidentFilterBar: what the supervisor picks becomes the store's filter (dates as whole
// UTC days, "to" inclusive), camera choices survive a refresh, typing waits a moment, and
// "Clear filters" empties everything with one signal.
#include "qt_test_application.h"
#include "vigil/widgets/review/incident_filter_bar.h"

#include <gtest/gtest.h>

#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDateEdit>
#include <QLineEdit>
#include <QSignalSpy>
#include <QTest>

namespace {

using vigil::incidents::ReviewState;
using vigil::widgets::IncidentFilterBar;

class IncidentFilterBarTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { vigil::test::ensureApplication(); }
};

TEST_F(IncidentFilterBarTest, StartsWithNoFilter) {
  IncidentFilterBar bar;
  const auto f = bar.filter();
  EXPECT_FALSE(f.since || f.until || f.camera || f.verdict || f.review || f.tag);
  EXPECT_FALSE(bar.fromEdit()->isEnabled());
  EXPECT_FALSE(bar.toEdit()->isEnabled());
}

TEST_F(IncidentFilterBarTest, ChoicesBecomeTheFilter) {
  IncidentFilterBar bar;
  bar.setCameras({QStringLiteral("cam-a"), QStringLiteral("cam-b")});
  QSignalSpy changed(&bar, &IncidentFilterBar::filterChanged);
  bar.fromCheck()->setChecked(true);
  EXPECT_TRUE(bar.fromEdit()->isEnabled());
  bar.fromEdit()->setDate(QDate(2026, 12, 1));
  bar.toCheck()->setChecked(true);
  bar.toEdit()->setDate(QDate(2026, 12, 13));
  bar.cameraBox()->setCurrentIndex(bar.cameraBox()->findData(QStringLiteral("cam-b")));
  bar.verdictBox()->setCurrentIndex(bar.verdictBox()->findData(QStringLiteral("knife")));
  bar.reviewBox()->setCurrentIndex(bar.reviewBox()->findData(QStringLiteral("escalated")));
  EXPECT_GE(changed.count(), 6);
  const auto f = bar.filter();
  EXPECT_EQ(f.since.value_or(""), "2026-12-01");
  EXPECT_EQ(f.until.value_or(""), "2026-12-14");  // the "to" day is included
  EXPECT_EQ(f.camera.value_or(""), "cam-b");
  EXPECT_EQ(f.verdict.value_or(""), "knife");
  ASSERT_TRUE(f.review.has_value());
  EXPECT_EQ(*f.review, ReviewState::Escalated);
  EXPECT_EQ(f.limit, -1);  // paging is the browser's business
}

TEST_F(IncidentFilterBarTest, TagTypingSettlesIntoOneSignal) {
  IncidentFilterBar bar;
  QSignalSpy changed(&bar, &IncidentFilterBar::filterChanged);
  QTest::keyClicks(bar.tagEdit(), QStringLiteral("  night "));
  EXPECT_EQ(changed.count(), 0);
  EXPECT_TRUE(vigil::test::waitUntil([&] { return changed.count() > 0; }, 2000));
  vigil::test::processEventsFor(400);
  EXPECT_EQ(changed.count(), 1);
  EXPECT_EQ(bar.filter().tag.value_or(""), "night");
}

TEST_F(IncidentFilterBarTest, CameraRefreshKeepsTheChoiceOrFallsBackToAll) {
  IncidentFilterBar bar;
  bar.setCameras({QStringLiteral("cam-a"), QStringLiteral("cam-b")});
  bar.cameraBox()->setCurrentIndex(2);
  QSignalSpy changed(&bar, &IncidentFilterBar::filterChanged);
  bar.setCameras({QStringLiteral("cam-b"), QStringLiteral("cam-c")});
  EXPECT_EQ(bar.cameraBox()->count(), 3);
  EXPECT_EQ(bar.filter().camera.value_or(""), "cam-b");
  EXPECT_EQ(changed.count(), 0);
  bar.setCameras({QStringLiteral("cam-c")});
  EXPECT_FALSE(bar.filter().camera.has_value());
  EXPECT_EQ(changed.count(), 1);  // the shown rows no longer match the old choice
}

TEST_F(IncidentFilterBarTest, ClearFiltersEmptiesEverythingWithOneSignal) {
  IncidentFilterBar bar;
  bar.fromCheck()->setChecked(true);
  bar.verdictBox()->setCurrentIndex(1);
  bar.tagEdit()->setText(QStringLiteral("x"));
  QSignalSpy changed(&bar, &IncidentFilterBar::filterChanged);
  bar.clearFilters();
  EXPECT_EQ(changed.count(), 1);
  const auto f = bar.filter();
  EXPECT_FALSE(f.since || f.verdict || f.tag);
  vigil::test::processEventsFor(400);  // the tag timer was stopped too
  EXPECT_EQ(changed.count(), 1);
}

}  // namespace
