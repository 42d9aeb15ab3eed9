#include "demo_users.h"

#include <QRandomGenerator>

namespace vigil::gui {

QString demoOperatorName() { return QStringLiteral("demo"); }
QString demoOperatorPassword() { return QStringLiteral("vigil-demo-operator"); }
QString demoSupervisorName() { return QStringLiteral("supervisor"); }

QString randomPassword() {
  static const QString alphabet = QStringLiteral("abcdefghijkmnpqrstuvwxyzABCDEFGHJKLMNPQRSTUVWXYZ23456789");
  QString out;
  for (int i = 0; i < 14; ++i)
    out += alphabet.at(static_cast<int>(QRandomGenerator::system()->bounded(static_cast<quint32>(alphabet.size()))));
  return out;
}

QVector<CreatedUser> createDemoUsers(incidents::IncidentStore& store) {
  using incidents::Role;
  QVector<CreatedUser> users = {
      {QStringLiteral("admin"), Role::Admin, randomPassword()},
      {demoSupervisorName(), Role::Supervisor, randomPassword()},
      {QStringLiteral("technician"), Role::Technician, randomPassword()},
      {demoOperatorName(), Role::Operator, demoOperatorPassword()},
  };
  const incidents::Actor admin =
      store.bootstrapUser(users[0].name.toStdString(), users[0].role, users[0].password.toStdString());
  for (int i = 1; i < users.size(); ++i)
    store.addUser(admin, users[i].name.toStdString(), users[i].role, users[i].password.toStdString());
  return users;
}

}  // namespace vigil::gui
