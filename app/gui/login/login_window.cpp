#include "login_window.h"
#include "vigil/widgets/common/headline_label.h"

#include <QEvent>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrentRun>

#include <exception>

namespace vigil::gui {

namespace {

QString roleText(incidents::Role role) {
  switch (role) {
    case incidents::Role::Operator: return LoginWindow::tr("operator");
    case incidents::Role::Technician: return LoginWindow::tr("technician");
    case incidents::Role::Supervisor: return LoginWindow::tr("supervisor");
    case incidents::Role::Admin: return LoginWindow::tr("admin");
  }
  return {};
}

}  // namespace

LoginWindow::LoginWindow(std::shared_ptr<incidents::IncidentStore> store, QThreadPool* storeThread,
                         QWidget* parent)
    : QWidget(parent, Qt::Window), store_(std::move(store)), storeThread_(storeThread) {
  setObjectName(QStringLiteral("loginWindow"));
  auto* layout = new QVBoxLayout(this);
  title_ = new widgets::HeadlineLabel(1.4, this);
  layout->addWidget(title_);
  auto* form = new QFormLayout;
  user_ = new QLineEdit(this);
  password_ = new QLineEdit(this);
  password_->setEchoMode(QLineEdit::Password);
  userLabel_ = new QLabel(this);
  passwordLabel_ = new QLabel(this);
  userLabel_->setBuddy(user_);
  passwordLabel_->setBuddy(password_);
  form->addRow(userLabel_, user_);
  form->addRow(passwordLabel_, password_);
  layout->addLayout(form);
  login_ = new QPushButton(this);
  login_->setDefault(true);
  layout->addWidget(login_);
  message_ = new QLabel(this);
  message_->setTextFormat(Qt::PlainText);  // store errors and user names are never markup
  message_->setWordWrap(true);
  layout->addWidget(message_);

  created_ = new QWidget(this);
  auto* createdLayout = new QVBoxLayout(created_);
  createdLayout->setContentsMargins(0, 8, 0, 0);
  createdText_ = new QLabel(created_);
  createdText_->setTextFormat(Qt::RichText);
  createdText_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  createdText_->setWordWrap(true);
  createdLayout->addWidget(createdText_);
  noted_ = new QPushButton(created_);
  createdLayout->addWidget(noted_);
  created_->hide();
  layout->addWidget(created_);

  connect(login_, &QPushButton::clicked, this, &LoginWindow::submit);
  connect(password_, &QLineEdit::returnPressed, this, &LoginWindow::submit);
  connect(user_, &QLineEdit::returnPressed, password_, qOverload<>(&QWidget::setFocus));
  connect(noted_, &QPushButton::clicked, this, [this] {
    createdText_->clear();  // shown once: gone from memory and screen
    created_->hide();
    adjustSize();
  });
  connect(&watcher_, &QFutureWatcher<Attempt>::finished, this, &LoginWindow::finished);
  retranslate();
  setMinimumWidth(420);
}

LoginWindow::~LoginWindow() { watcher_.waitForFinished(); }

void LoginWindow::retranslate() {
  setWindowTitle(tr("Vigil — log in"));
  title_->setText(tr("Log in to the Vigil workstation"));
  userLabel_->setText(tr("&User"));
  passwordLabel_->setText(tr("&Password"));
  login_->setText(tr("&Log in"));
  noted_->setText(tr("I have noted these passwords"));
}

void LoginWindow::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) retranslate();
  QWidget::changeEvent(event);
}

void LoginWindow::showCreatedUsers(const QVector<CreatedUser>& users) {
  QString rows;
  for (const CreatedUser& u : users)
    rows += QStringLiteral("<tr><td>%1</td><td>%2&nbsp;&nbsp;</td><td><tt>%3</tt></td></tr>")
                .arg(u.name.toHtmlEscaped(), roleText(u.role), u.password.toHtmlEscaped());
  createdText_->setText(tr("<b>First run: the simulated station's users were created.</b> Note these "
                           "passwords now; they are shown this once only.") +
                        QStringLiteral("<table cellspacing=\"4\">%1</table>").arg(rows));
  created_->show();
  adjustSize();
}

void LoginWindow::reset(const QString& reason) {
  password_->clear();
  message_->setText(reason);
  setEnabled(true);
  (user_->text().isEmpty() ? user_ : password_)->setFocus();
}

QString LoginWindow::messageText() const { return message_->text(); }

QString LoginWindow::createdUsersText() const { return created_->isVisible() ? createdText_->text() : QString(); }

std::optional<incidents::Actor> LoginWindow::takeActor() {
  std::optional<incidents::Actor> out;
  out.swap(actor_);
  return out;
}

void LoginWindow::submit() {
  if (watcher_.isRunning()) return;
  const std::string name = user_->text().trimmed().toStdString();
  const std::string password = password_->text().toStdString();
  if (name.empty()) {
    message_->setText(tr("Enter your user name."));
    user_->setFocus();
    return;
  }
  message_->setText(tr("Checking…"));
  login_->setEnabled(false);
  std::shared_ptr<incidents::IncidentStore> store = store_;
  watcher_.setFuture(QtConcurrent::run(storeThread_, [store, name, password]() -> Attempt {
    Attempt a;
    try {
      a.actor.emplace(store->login(name, password));
    } catch (const std::exception& e) {
      a.error = QString::fromUtf8(e.what());
    }
    return a;
  }));
}

void LoginWindow::finished() {
  Attempt a = watcher_.result();
  login_->setEnabled(true);
  password_->clear();
  if (!a.actor) {
    message_->setText(a.error);
    password_->setFocus();
    return;
  }
  message_->clear();
  actor_ = std::move(a.actor);
  emit loggedIn();
}

}  // namespace vigil::gui
