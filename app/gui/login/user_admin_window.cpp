#include "user_admin_window.h"

#include <QComboBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QTreeWidget>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrentRun>

#include <exception>

#include "demo_users.h"

namespace vigil::gui {

namespace {

using incidents::Role;

QString roleText(Role role) {
  switch (role) {
    case Role::Operator: return UserAdminWindow::tr("operator");
    case Role::Technician: return UserAdminWindow::tr("technician");
    case Role::Supervisor: return UserAdminWindow::tr("supervisor");
    case Role::Admin: return UserAdminWindow::tr("admin");
  }
  return {};
}

QComboBox* roleBox(QWidget* parent) {
  auto* box = new QComboBox(parent);
  for (Role r : {Role::Operator, Role::Technician, Role::Supervisor, Role::Admin})
    box->addItem(roleText(r), static_cast<int>(r));
  return box;
}

}  // namespace

UserAdminWindow::UserAdminWindow(std::shared_ptr<incidents::IncidentStore> store, const incidents::Actor& actor,
                                 QThreadPool* storeThread, QWidget* parent)
    : QWidget(parent, Qt::Window), store_(std::move(store)), actor_(actor), storeThread_(storeThread) {
  setObjectName(QStringLiteral("userAdminWindow"));
  setWindowTitle(tr("Vigil — users"));
  auto* layout = new QVBoxLayout(this);
  list_ = new QTreeWidget(this);
  list_->setRootIsDecorated(false);
  list_->setHeaderLabels({tr("User"), tr("Role"), tr("State"), tr("Failed logins"), tr("Cameras")});
  layout->addWidget(list_, 1);

  auto* selected = new QHBoxLayout;
  role_ = roleBox(this);
  auto* setRoleButton = new QPushButton(tr("Set &role"), this);
  auto* resetButton = new QPushButton(tr("Reset &password"), this);
  selected->addWidget(new QLabel(tr("Selected user:"), this));
  selected->addWidget(role_);
  selected->addWidget(setRoleButton);
  selected->addWidget(resetButton);
  selected->addStretch(1);
  layout->addLayout(selected);

  auto* add = new QGroupBox(tr("Add a user"), this);
  auto* form = new QFormLayout(add);
  newName_ = new QLineEdit(add);
  newRole_ = roleBox(add);
  newPassword_ = new QLineEdit(add);
  newPassword_->setEchoMode(QLineEdit::Password);
  auto* addButton = new QPushButton(tr("&Add user"), add);
  form->addRow(tr("Name"), newName_);
  form->addRow(tr("Role"), newRole_);
  form->addRow(tr("Password"), newPassword_);
  form->addRow(QString(), addButton);
  layout->addWidget(add);
  message_ = new QLabel(this);
  message_->setWordWrap(true);
  message_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  layout->addWidget(message_);

  connect(addButton, &QPushButton::clicked, this, [this] {
    addUser(newName_->text().trimmed(), static_cast<Role>(newRole_->currentData().toInt()), newPassword_->text());
    newPassword_->clear();
  });
  connect(setRoleButton, &QPushButton::clicked, this, [this] {
    setRole(selectedUser(), static_cast<Role>(role_->currentData().toInt()));
  });
  connect(resetButton, &QPushButton::clicked, this, [this] { resetPassword(selectedUser()); });
  connect(list_, &QTreeWidget::currentItemChanged, this, [this](QTreeWidgetItem* item) {
    if (item) role_->setCurrentIndex(role_->findData(item->data(1, Qt::UserRole)));
  });
  connect(&watcher_, &QFutureWatcher<Outcome>::finished, this, &UserAdminWindow::done);
  resize(700, 500);
  reload();
}

UserAdminWindow::~UserAdminWindow() { watcher_.waitForFinished(); }

QString UserAdminWindow::messageText() const { return message_->text(); }

QString UserAdminWindow::selectedUser() const {
  return list_->currentItem() ? list_->currentItem()->text(0) : QString();
}

void UserAdminWindow::run(std::function<QString(incidents::IncidentStore&, const incidents::Actor&)> action) {
  if (watcher_.isRunning()) {
    message_->setText(tr("Busy; try again in a moment"));
    return;
  }
  std::shared_ptr<incidents::IncidentStore> s = store_;
  const incidents::Actor a = actor_;
  watcher_.setFuture(QtConcurrent::run(storeThread_, [s, a, action]() -> Outcome {
    Outcome o;
    try {
      if (action) o.message = action(*s, a);
    } catch (const std::exception& e) {
      o.message = QString::fromUtf8(e.what());
      o.ok = false;
    }
    try {
      o.users = s->users(a);
    } catch (const std::exception& e) {
      if (o.ok) o.message = QString::fromUtf8(e.what());
      o.ok = false;
    }
    return o;
  }));
}

void UserAdminWindow::reload() { run({}); }

void UserAdminWindow::addUser(const QString& name, Role role, const QString& password) {
  run([name, role, password](incidents::IncidentStore& s, const incidents::Actor& a) {
    s.addUser(a, name.toStdString(), role, password.toStdString());
    return tr("User %1 added as %2").arg(name, roleText(role));
  });
}

void UserAdminWindow::setRole(const QString& name, Role role) {
  if (name.isEmpty()) {
    message_->setText(tr("Select a user first"));
    return;
  }
  run([name, role](incidents::IncidentStore& s, const incidents::Actor& a) {
    s.setRole(a, name.toStdString(), role);
    return tr("%1 is now %2").arg(name, roleText(role));
  });
}

void UserAdminWindow::resetPassword(const QString& name) {
  if (name.isEmpty()) {
    message_->setText(tr("Select a user first"));
    return;
  }
  const QString password = randomPassword();
  run([name, password](incidents::IncidentStore& s, const incidents::Actor& a) {
    s.setPassword(a, name.toStdString(), password.toStdString());
    return tr("New password of %1 (shown once, tell it in person): %2").arg(name, password);
  });
}

void UserAdminWindow::done() {
  const Outcome o = watcher_.result();
  const QString current = selectedUser();
  list_->clear();
  for (const incidents::UserInfo& u : o.users) {
    auto* item = new QTreeWidgetItem(list_, {QString::fromStdString(u.name), roleText(u.role),
                                             u.locked ? tr("locked") : tr("active"),
                                             QString::number(u.failedAttempts),
                                             u.cameras.empty() ? tr("all") : QString::fromStdString(u.cameras)});
    item->setData(1, Qt::UserRole, static_cast<int>(u.role));
    if (item->text(0) == current) list_->setCurrentItem(item);
  }
  for (int c = 0; c < 4; ++c) list_->resizeColumnToContents(c);
  if (!o.message.isEmpty() || !o.ok) message_->setText(o.message);
  emit changed();
}

}  // namespace vigil::gui
