#pragma once
// The verdict of an analysis in large type on a band of a colour readable across a control
// room (knife: red, umbrella: green, uncertain: amber), with the confidence and the reason,
// the template distances as a bar chart and the normals' profile across the item against
// the templates' (when the engine gives it). Under them the "Raise incident" button (an
// action of the window) and the id of the incident raised.
// It shows what the engine decided, worded in the reader's language when it is shown (and
// again when the language changes), with the tree's object class and its functionality.

#include <QMap>
#include <optional>
#include <QString>
#include <QWidget>

#include "vigil/record/analysis_record.h"
#include "vigil/widgets/analysis/profile_chart.h"

class QAction;
class QLabel;
class QToolButton;

namespace vigil::widgets {

class DistanceChart;

class VerdictPanel : public QWidget {
  Q_OBJECT

 public:
  enum class State { Empty, Pending, Shown, Failed };

  explicit VerdictPanel(QWidget* parent = nullptr);

  // The engine's verdict; distances per template (engine names: "half-cylinder", ...);
  // without an object class, why there is none (objectProblem, shown as it is).
  void showVerdict(const vigil::VerdictAccount& verdict, const QMap<QString, double>& distances = {},
                   const QString& objectProblem = QString());
  // A verdict stored before the engine kept its reason code: the reason as it was stored.
  void showStoredVerdict(vigil::VerdictLabel label, double confidence, const QString& storedReason,
                         const QMap<QString, double>& distances = {});
  void showPending();
  void showFailure(const QString& message);
  void clear();

  State state() const { return state_; }
  QString verdictText() const;
  QString detailText() const;
  // The object class and its functionality (empty without a tree's answer).
  QString objectText() const;
  // The colour of the verdict's type (for tests).
  QColor verdictColour() const;

  static QColor colourFor(vigil::VerdictLabel label);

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
  vigil::VerdictAccount verdict_;
  QString failure_, objectProblem_;
  std::optional<QString> storedReason_;  // showStoredVerdict's
  QMap<QString, double> distances_;
  QLabel* title_ = nullptr;
  QLabel* detail_ = nullptr;
  QLabel* object_ = nullptr;
  DistanceChart* distanceChart_ = nullptr;
  ProfileChart* profileChart_ = nullptr;
  QToolButton* raiseButton_ = nullptr;
  QLabel* incident_ = nullptr;
  QColor colour_;
};

}  // namespace vigil::widgets
