#include "vigil/incidents/change_listener.h"

#include "db.h"

namespace vigil::incidents {

ChangeListener::ChangeListener(const std::string& location) {
  if (!detail::isPostgresUri(location)) return;
  db_ = detail::openPostgres(location, 5000);
  db_->changeSocket();  // LISTEN now
}

ChangeListener::~ChangeListener() = default;

int ChangeListener::socket() const { return db_ ? db_->changeSocket() : -1; }

std::vector<std::int64_t> ChangeListener::take() { return db_ ? db_->takeChanges() : std::vector<std::int64_t>{}; }

}  // namespace vigil::incidents
