#pragma once
// The verdict of an analysis in large type on a band of a colour readable across a control
// room (knife: red, umbrella: green, uncertain: amber), with the confidence and the reason,
// the template distances as a bar chart and the normals' profile across the item against
// the templates' (when the engine gives it). Under them the "Raise incident" button (an
// action of the window) and the id of the incident raised.
// It shows what the engine decided; when the build has no classifier it says so instead
// of showing anything that could pass for a verdict.

#include <QMap>
#include <QString>
#include <QWidget>

#include "vigil/widgets/profile_chart.h"

class QAction;
class QLabel;
class QToolButton;

namespace vigil::widgets {

class DistanceChart;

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

  // The profile across the item, or why there is none.
  void setProfiles(const ProfileSet& profiles);
  void showNoProfile(const QString& why);
  DistanceChart* distanceChart() const { return distanceChart_; }
  ProfileChart* profileChart() const { return profileChart_; }

  // The button under the verdict triggers `action` (not owned).
  void setRaiseAction(QAction* action);
  // "Incident 12 raised" and the like (empty: hidden).
  void setIncidentText(const QString& text);
  QString incidentText() const;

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
  DistanceChart* distanceChart_ = nullptr;
  ProfileChart* profileChart_ = nullptr;
  QToolButton* raiseButton_ = nullptr;
  QLabel* incident_ = nullptr;
  QColor colour_;
};

}  // namespace vigil::widgets
