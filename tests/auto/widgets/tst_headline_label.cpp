// The headline type (verdict, zone status, titles): bold, a fixed factor of the application's
// font, and it follows a new application font at once (View ▸ Larger text), not after a
// restart.
#include "qt_test_application.h"
#include "vigil/widgets/common/headline_label.h"
#include "vigil/widgets/analysis/verdict_panel.h"

#include <gtest/gtest.h>

#include <QApplication>
#include <QLabel>

namespace {

using vigil::widgets::HeadlineLabel;

class HeadlineLabelTest : public ::testing::Test {
 protected:
  void SetUp() override {
    vigil::test::ensureApplication();
    saved_ = QApplication::font();
  }
  void TearDown() override { QApplication::setFont(saved_); }
  static void setApplicationPointSize(double points) {
    QFont f = QApplication::font();
    f.setPointSizeF(points);
    QApplication::setFont(f);
  }
  QFont saved_;
};

TEST_F(HeadlineLabelTest, IsBoldAndScaledFromTheApplicationFont) {
  setApplicationPointSize(10.0);
  HeadlineLabel label(2.0);
  EXPECT_TRUE(label.font().bold());
  EXPECT_DOUBLE_EQ(label.font().pointSizeF(), 20.0);
}

TEST_F(HeadlineLabelTest, FollowsANewApplicationFontAtOnce) {
  setApplicationPointSize(10.0);
  QWidget parent;
  auto* label = new HeadlineLabel(1.5, &parent);
  auto* plain = new QLabel(&parent);
  EXPECT_DOUBLE_EQ(label->font().pointSizeF(), 15.0);
  setApplicationPointSize(14.0);
  EXPECT_DOUBLE_EQ(label->font().pointSizeF(), 21.0) << "at once";
  QCoreApplication::processEvents();
  EXPECT_DOUBLE_EQ(plain->font().pointSizeF(), 14.0) << "Qt's own propagation, for comparison";
  EXPECT_DOUBLE_EQ(label->font().pointSizeF(), 21.0) << "not undone by Qt's propagation";
  EXPECT_TRUE(label->font().bold());
  setApplicationPointSize(8.0);
  EXPECT_DOUBLE_EQ(label->font().pointSizeF(), 12.0);
}

TEST_F(HeadlineLabelTest, TheVerdictHeadlineGrowsWithTheText) {
  setApplicationPointSize(10.0);
  vigil::widgets::VerdictPanel panel;
  auto* title = panel.findChild<HeadlineLabel*>();
  ASSERT_NE(title, nullptr);
  const double before = title->font().pointSizeF();
  setApplicationPointSize(13.0);
  EXPECT_NEAR(title->font().pointSizeF(), before * 1.3, 1e-9);
}

}  // namespace
