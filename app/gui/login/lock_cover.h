#pragma once
// What a locked workstation shows: an opaque cover over the whole operator screen (camera
// pictures, maps, verdict, alarm list, menus) naming who locked it, so a passer-by sees no
// picture and no incident data. Floating docks are separate windows: they are hidden while
// the cover is up and come back at unlock. The live video keeps running behind it.

#include <QList>
#include <QPointer>
#include <QWidget>

class QDockWidget;
class QLabel;

namespace vigil::gui {

class LockCover : public QWidget {
  Q_OBJECT

 public:
  explicit LockCover(QWidget& window);

  // Up over the window (`user` locked it; empty: nobody logged in yet).
  void cover(const QString& user);
  void uncover();
  bool covering() const { return isVisible(); }
  QString text() const;

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;
  void changeEvent(QEvent* event) override;

 private:
  void retranslate();

  QWidget& window_;
  QLabel* title_ = nullptr;
  QLabel* who_ = nullptr;
  QString user_;
  QList<QPointer<QDockWidget>> hiddenDocks_;
};

}  // namespace vigil::gui
