// CommandLine: the options of `vigil`, their defaults and the errors, without any
// application object.
#include "command_line.h"

#include <gtest/gtest.h>

namespace {

using vigil::gui::CommandLine;

QStringList args(std::initializer_list<const char*> list) {
  QStringList result{QStringLiteral("vigil")};
  for (const char* a : list) result << QString::fromUtf8(a);
  return result;
}

TEST(CommandLine, Defaults) {
  CommandLine cl;
  ASSERT_EQ(cl.parse(args({})), CommandLine::Action::Run) << cl.errorText().toStdString();
  const auto o = cl.options();
  EXPECT_TRUE(o.language.isEmpty());
  EXPECT_EQ(o.scene, QStringLiteral("station"));
  EXPECT_EQ(o.seed, 1u);
  EXPECT_TRUE(o.screenshotPath.isEmpty());
  EXPECT_EQ(o.timeoutSeconds, 30);
  EXPECT_EQ(o.screenshotFrames, 3);
}

TEST(CommandLine, AllOptions) {
  CommandLine cl;
  ASSERT_EQ(cl.parse(args({"--lang", "FR", "--scene", "umbrella", "--seed", "4294967295",
                           "--screenshot", "out.png", "--timeout", "5"})),
            CommandLine::Action::Run)
      << cl.errorText().toStdString();
  const auto o = cl.options();
  EXPECT_EQ(o.language, QStringLiteral("fr"));
  EXPECT_EQ(o.scene, QStringLiteral("umbrella"));
  EXPECT_EQ(o.seed, 4294967295u);
  EXPECT_EQ(o.screenshotPath, QStringLiteral("out.png"));
  EXPECT_EQ(o.timeoutSeconds, 5);
  ASSERT_EQ(cl.parse(args({"--scene=knife", "--lang=en"})), CommandLine::Action::Run);
  EXPECT_EQ(cl.options().scene, QStringLiteral("knife"));
  EXPECT_EQ(cl.options().language, QStringLiteral("en"));
}

TEST(CommandLine, VersionAndHelp) {
  CommandLine cl;
  EXPECT_EQ(cl.parse(args({"--version"})), CommandLine::Action::Version);
  EXPECT_EQ(cl.parse(args({"-v"})), CommandLine::Action::Version);
  EXPECT_EQ(cl.parse(args({"--help"})), CommandLine::Action::Help);
  EXPECT_EQ(cl.parse(args({"--scene", "garden", "--version"})), CommandLine::Action::Version);
}

TEST(CommandLine, ErrorsSayWhatIsWrong) {
  struct Case {
    std::initializer_list<const char*> arguments;
    const char* mentions;
  };
  const Case cases[] = {
      {{"--scene", "garden"}, "garden"},
      {{"--seed", "-3"}, "-3"},
      {{"--seed", "4294967296"}, "4294967296"},
      {{"--seed", "abc"}, "abc"},
      {{"--lang", "de"}, "de"},
      {{"--timeout", "0"}, "0"},
      {{"stray"}, "stray"},
      {{"--screenshot"}, "screenshot"},
      {{"--view", "cellar"}, "cellar"},
  };
  for (const Case& c : cases) {
    CommandLine cl;
    EXPECT_EQ(cl.parse(args(c.arguments)), CommandLine::Action::Error) << c.mentions;
    EXPECT_TRUE(cl.errorText().contains(QString::fromUtf8(c.mentions)))
        << cl.errorText().toStdString();
    EXPECT_FALSE(cl.hasUnknownOptions());
  }
  CommandLine cl;
  EXPECT_EQ(cl.parse(args({"-platform", "offscreen"})), CommandLine::Action::Error);
  EXPECT_TRUE(cl.hasUnknownOptions());
  EXPECT_TRUE(cl.unknownOptionsAreQtOptions());  // parsed again after QApplication
  EXPECT_EQ(cl.parse(args({"--no-such-option"})), CommandLine::Action::Error);
  EXPECT_TRUE(cl.hasUnknownOptions());
  EXPECT_FALSE(cl.unknownOptionsAreQtOptions());  // refused at once, no display needed
}

TEST(CommandLine, ViewIsOperatorUnlessReviewIsAsked) {
  CommandLine cl;
  ASSERT_EQ(cl.parse(args({})), CommandLine::Action::Run);
  EXPECT_EQ(cl.options().view, QStringLiteral("operator"));
  CommandLine review;
  ASSERT_EQ(review.parse(args({"--view", "review", "--demo"})), CommandLine::Action::Run);
  EXPECT_EQ(review.options().view, QStringLiteral("review"));
  EXPECT_TRUE(review.options().demo);
}

// The scripted runs of a control room (docs/make-control-room-screenshots.py): a user of the
// log, a raised incident, the live review's next incident.
TEST(CommandLine, ScriptedRunsAsAUser) {
  CommandLine cl;
  ASSERT_EQ(cl.parse(args({"--demo", "--raise", "--user", "op1", "--screenshot", "ws.png"})), CommandLine::Action::Run)
      << cl.errorText().toStdString();
  EXPECT_EQ(cl.options().user, QStringLiteral("op1"));
  EXPECT_TRUE(cl.options().raise);
  EXPECT_FALSE(cl.options().waitNew);
  ASSERT_EQ(cl.parse(args({"--view", "review", "--user", "sup", "--screenshot", "r.png", "--wait-new"})),
            CommandLine::Action::Run)
      << cl.errorText().toStdString();
  EXPECT_TRUE(cl.options().waitNew);
  EXPECT_FALSE(cl.options().raise);
  // A person at the workstation logs in: --user is for scripted runs only.
  EXPECT_EQ(cl.parse(args({"--user", "op1"})), CommandLine::Action::Error);
  EXPECT_TRUE(cl.errorText().contains(QStringLiteral("--screenshot"))) << cl.errorText().toStdString();
  EXPECT_EQ(cl.parse(args({"--user", "", "--screenshot", "a.png"})), CommandLine::Action::Error);
  EXPECT_EQ(cl.parse(args({"--raise", "--screenshot", "a.png"})), CommandLine::Action::Error);
  EXPECT_TRUE(cl.errorText().contains(QStringLiteral("--demo"))) << cl.errorText().toStdString();
  EXPECT_EQ(cl.parse(args({"--wait-new", "--user", "sup", "--screenshot", "a.png"})), CommandLine::Action::Error);
  EXPECT_EQ(cl.parse(args({"--view", "review", "--wait-new", "--screenshot", "a.png"})), CommandLine::Action::Error);
}

TEST(CommandLine, SystemLanguageIsFrOrEn) {
  const QString lang = CommandLine::systemLanguage();
  EXPECT_TRUE(lang == QLatin1String("fr") || lang == QLatin1String("en"));
}

}  // namespace
