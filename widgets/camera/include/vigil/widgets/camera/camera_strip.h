#pragma once
// The strip of the station's cameras: one tile per camera with a small picture, its name
// and its health (frame rate, or the failure). The large view shows the selected camera;
// clicking a tile (or Enter on it) asks for that camera. Display only: the application
// gives the tiles their pictures (a few per second are enough) and health.

#include <QImage>
#include <QString>
#include <QVector>
#include <QWidget>

class QBoxLayout;
class QToolButton;

namespace vigil::widgets {

class CameraStrip : public QWidget {
  Q_OBJECT

 public:
  static constexpr int kThumbWidth = 160;

  explicit CameraStrip(QWidget* parent = nullptr);

  int cameraCount() const { return static_cast<int>(tiles_.size()); }
  // Adds a camera (returns its index) or renames one.
  int addCamera(const QString& name);
  void setCameraName(int index, const QString& name);
  // The tile's picture (scaled to kThumbWidth for display) and health line.
  void setThumbnail(int index, const QImage& image);
  // `healthy` false shows the text as a failure (red).
  void setHealth(int index, const QString& text, bool healthy);
  void setCurrent(int index);
  // Tiles side by side (a strip above or below the picture) or stacked (beside it).
  void setOrientation(Qt::Orientation orientation);
  Qt::Orientation orientation() const;
  int current() const { return current_; }
  // For tests: the tile's text (name and health) and whether it has a picture.
  QString tileText(int index) const;
  bool hasThumbnail(int index) const;

 signals:
  void cameraRequested(int index);

 private:
  struct Tile {
    QToolButton* button = nullptr;
    QString name;
    QString health;
    bool healthy = true;
    bool hasPicture = false;
  };
  void refresh(int index);

  QVector<Tile> tiles_;
  QBoxLayout* layout_ = nullptr;
  int current_ = -1;
};

}  // namespace vigil::widgets
