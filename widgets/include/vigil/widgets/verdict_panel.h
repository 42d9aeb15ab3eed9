#pragma once
// The verdict of an analysis in large type, in a colour readable across a control room
// (knife: red, umbrella: green, uncertain: amber), with the confidence and the reason.
// It shows what the engine decided; when the build has no classifier it says so instead
// of showing anything that could pass for a verdict.

#include <QMap>
#include <QString>
#include <QWidget>

class QLabel;

namespace vigil::widgets {

class VerdictPanel : public QWidget {
  Q_OBJECT

 public:
  enum class State { Empty, Unavailable, Pending, Shown, Failed };

  explicit VerdictPanel(QWidget* parent = nullptr);

  // `verdict`: "knife", "umbrella" or "uncertain" (anything else shows as uncertain);
  // confidence in [0, 1]; reason as the engine gave it; distances per template.
  void showVerdict(const QString& verdict, double confidence, const QString& reason,
                   const QMap<QString, double>& distances = {});
  // This build has no classifier.
  void showUnavailable();
  void showPending();
  void showFailure(const QString& message);
  void clear();

  State state() const { return state_; }
  QString verdictText() const;
  QString detailText() const;
  // The colour of the verdict's type (for tests).
  QColor verdictColour() const;

  static QColor colourFor(const QString& verdict);

 protected:
  void changeEvent(QEvent* event) override;

 private:
  void refresh();

  State state_ = State::Empty;
  QString verdict_, reason_, failure_;
  double confidence_ = 0;
  QMap<QString, double> distances_;
  QLabel* title_ = nullptr;
  QLabel* detail_ = nullptr;
};

}  // namespace vigil::widgets
