// The dark theme: dark window and base, light text, readable contrast, Fusion style.
#include "qt_test_application.h"
#include "vigil/widgets/common/dark_theme.h"

#include <gtest/gtest.h>

#include <QApplication>
#include <QStyle>

namespace {

TEST(DarkTheme, PaletteIsDarkWithReadableText) {
  vigil::test::ensureApplication();
  const QPalette p = vigil::widgets::darkPalette();
  EXPECT_LT(p.color(QPalette::Window).lightness(), 70);
  EXPECT_LT(p.color(QPalette::Base).lightness(), 70);
  EXPECT_GT(p.color(QPalette::WindowText).lightness(), 180);
  EXPECT_GT(p.color(QPalette::Text).lightness(), 180);
  EXPECT_GT(p.color(QPalette::ButtonText).lightness() - p.color(QPalette::Button).lightness(), 120);
  EXPECT_LT(p.color(QPalette::Disabled, QPalette::Text).lightness(),
            p.color(QPalette::Active, QPalette::Text).lightness());
}

TEST(DarkTheme, AppliesFusionAndThePalette) {
  QApplication& app = vigil::test::ensureApplication();
  vigil::widgets::applyDarkTheme(app);
  EXPECT_EQ(QApplication::style()->name().toLower(), QStringLiteral("fusion"));
  EXPECT_EQ(QApplication::palette().color(QPalette::Window),
            vigil::widgets::darkPalette().color(QPalette::Window));
}

}  // namespace
