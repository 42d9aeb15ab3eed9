#pragma once
// The simulated station's demo users, created on the first run of an empty incident log:
// an admin, a supervisor, a technician and the operator "demo" (the same account as
// `vigil-cli incidents demo`, with its documented demo password). The others get fresh
// random passwords that the login shows once; they are stored only as Argon2id hashes.

#include <QString>
#include <QVector>

#include "vigil/incidents/incident_store.h"

namespace vigil::gui {

struct CreatedUser {
  QString name;
  incidents::Role role = incidents::Role::Operator;
  QString password;
};

// "demo" and its password (shared with vigil-cli and IncidentRecorder::useDemoOperator).
QString demoOperatorName();
QString demoOperatorPassword();
QString demoSupervisorName();  // "supervisor"

// 14 characters from an alphabet without look-alikes (no 0/O, 1/l/I), from the system's
// random generator.
QString randomPassword();

// Creates the four demo users in `store`, which must have no user yet (PermissionError
// otherwise). Slow (Argon2id per user): call it on the store's thread.
QVector<CreatedUser> createDemoUsers(incidents::IncidentStore& store);

}  // namespace vigil::gui
