#pragma once
// A typed settings entry (like QGIS's QgsSettingsEntry): the key, its default and what it
// means are written once, next to the class that uses it. The key may hold one "%1",
// filled in per call (a camera's name, for instance). Values live in the application's
// QSettings.

#include <QSettings>
#include <QString>
#include <QVariant>

namespace vigil::widgets {

template <typename T>
class SettingsEntry {
 public:
  SettingsEntry(QString keyPattern, T defaultValue, QString description)
      : pattern_(std::move(keyPattern)),
        default_(std::move(defaultValue)),
        description_(std::move(description)) {}

  // The key with "%1" replaced by `dynamic` (slashes in it become underscores so that it
  // stays one key level).
  QString key(const QString& dynamic = {}) const {
    if (!pattern_.contains(QLatin1String("%1"))) return pattern_;
    QString part = dynamic;
    part.replace(QLatin1Char('/'), QLatin1Char('_')).replace(QLatin1Char('\\'), QLatin1Char('_'));
    return pattern_.arg(part);
  }
  const T& defaultValue() const { return default_; }
  const QString& description() const { return description_; }

  bool exists(const QString& dynamic = {}) const { return QSettings().contains(key(dynamic)); }
  // The stored value, or the default when there is none or it has another type.
  T value(const QString& dynamic = {}) const {
    const QVariant v = QSettings().value(key(dynamic));
    if (!v.isValid() || !v.canConvert<T>()) return default_;
    return v.template value<T>();
  }
  void setValue(const T& value, const QString& dynamic = {}) const {
    QSettings().setValue(key(dynamic), QVariant::fromValue(value));
  }
  void remove(const QString& dynamic = {}) const { QSettings().remove(key(dynamic)); }

 private:
  QString pattern_;
  T default_;
  QString description_;
};

}  // namespace vigil::widgets
