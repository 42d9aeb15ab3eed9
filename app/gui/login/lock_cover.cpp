#include "lock_cover.h"

#include <QDockWidget>
#include <QEvent>
#include <QLabel>
#include <QVBoxLayout>

#include "vigil/widgets/common/headline_label.h"

namespace vigil::gui {

LockCover::LockCover(QWidget& window) : QWidget(&window), window_(window) {
  setObjectName(QStringLiteral("lockCover"));
  setAutoFillBackground(true);  // opaque: nothing of the screen shows through
  setBackgroundRole(QPalette::Window);
  auto* layout = new QVBoxLayout(this);
  layout->addStretch();
  title_ = new widgets::HeadlineLabel(1.6, this);
  title_->setAlignment(Qt::AlignCenter);
  layout->addWidget(title_);
  who_ = new QLabel(this);
  who_->setTextFormat(Qt::PlainText);  // a user name is never markup
  who_->setAlignment(Qt::AlignCenter);
  who_->setWordWrap(true);
  layout->addWidget(who_);
  layout->addStretch();
  window_.installEventFilter(this);
  hide();
  retranslate();
}

void LockCover::retranslate() {
  title_->setText(tr("Workstation locked"));
  who_->setText(user_.isEmpty() ? tr("Log in to see the cameras and incidents.")
                                : tr("Locked by %1. Their password unlocks it; another user may log in.").arg(user_));
}

void LockCover::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) retranslate();
  QWidget::changeEvent(event);
}

void LockCover::cover(const QString& user) {
  user_ = user;
  retranslate();
  for (QDockWidget* dock : window_.findChildren<QDockWidget*>())
    if (dock->isFloating() && dock->isVisible()) {
      hiddenDocks_.append(dock);
      dock->hide();
    }
  setGeometry(window_.rect());
  show();
  raise();
}

void LockCover::uncover() {
  hide();
  for (const QPointer<QDockWidget>& dock : hiddenDocks_)
    if (dock) dock->show();
  hiddenDocks_.clear();
}

QString LockCover::text() const { return title_->text() + QLatin1Char('\n') + who_->text(); }

bool LockCover::eventFilter(QObject* watched, QEvent* event) {
  if (watched == &window_ && isVisible()) {
    if (event->type() == QEvent::Resize) setGeometry(window_.rect());
    // A dock or tool bar added or raised later must not end up above the cover.
    if (event->type() == QEvent::ChildAdded || event->type() == QEvent::LayoutRequest) raise();
  }
  return QWidget::eventFilter(watched, event);
}

}  // namespace vigil::gui
