#pragma once
// Typed errors of the incident store. Each message says what happened and what to do.
// Those the user can fix (bad password, missing right, full disk, locked database, wrong
// file) derive from InputError / OutputError, so vigil-cli maps them to exit code 2.

#include "vigil/core/error.h"

namespace vigil::incidents {

// The file is not a Vigil incident database, or its schema is newer than this program.
class SchemaError : public InputError {
 public:
  using InputError::InputError;
};

// Unknown user, wrong password, or an account locked after repeated failures.
class AuthError : public InputError {
 public:
  using InputError::InputError;
};

// The acting user's role does not allow the operation (enforced in the store).
class PermissionError : public InputError {
 public:
  using InputError::InputError;
};

// The disk (or the database's page quota) is full. Nothing of the failed operation was
// written; everything committed before is intact. Retry once space is back.
class StoreFullError : public OutputError {
 public:
  using OutputError::OutputError;
};

// Another process holds the database locked beyond the busy timeout. Nothing was written;
// retry once the lock is released.
class StoreBusyError : public OutputError {
 public:
  using OutputError::OutputError;
};

// The database server cannot be reached (down, network, wrong host). Nothing was written;
// a workstation keeps logging into its local spool meanwhile.
class StoreUnreachableError : public OutputError {
 public:
  using OutputError::OutputError;
};

}  // namespace vigil::incidents
