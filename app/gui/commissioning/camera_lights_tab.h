#pragma once
// The commissioning Camera & lights tab of one camera: where its frames come from (the
// simulator, a USB index, a stream URL, a video file, an image folder) with a Test that
// opens the source off the GUI thread and shows frames, rate and size or the one-line
// error; the relay boards found, a test button per relay and which relay is light 1, 2, …;
// each light's position and aim (metres, camera frame); the settle time and the watchdog;
// and the Test sequence. Every edit goes through the StationDocument (undoable until the
// station is saved). "Calibrate timing" arrives with the timing calibration.

#include "rig_checks.h"

#include <QFutureWatcher>
#include <QPointer>
#include <QVector>
#include <QWidget>

#include <functional>

class QComboBox;
class QDoubleSpinBox;
class QGroupBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QSpinBox;
class QTableWidget;
class QFormLayout;
class QGridLayout;

namespace vigil::widgets {
class CameraView;
}

namespace vigil::gui {

class SequencePanel;
class StationDocument;

class CameraLightsTab : public QWidget {
  Q_OBJECT

 public:
  // The light table's columns.
  enum Column { RelayColumn, PosX, PosY, PosZ, AimX, AimY, AimZ, ColumnCount };

  explicit CameraLightsTab(QWidget* parent = nullptr);
  ~CameraLightsTab() override;

  void setStation(StationDocument* document, int camera);
  // Where relay boards are found (tests: a fake transport); empty: libusb.
  void setUsbFactory(UsbFactory usb);

  QComboBox* sourceKind() const { return sourceKind_; }
  QComboBox* simScene() const { return simScene_; }
  QSpinBox* simSeed() const { return simSeed_; }
  QSpinBox* usbIndex() const { return usbIndex_; }
  QLineEdit* location() const { return location_; }
  QDoubleSpinBox* fps() const { return fps_; }
  QPushButton* testSourceButton() const { return testSource_; }
  widgets::CameraView* sourcePreview() const { return preview_; }
  QString sourceText() const { return sourceText_; }
  bool testingSource() const { return sourceWatcher_.isRunning(); }

  QComboBox* lightsKind() const { return lightsKind_; }
  QComboBox* boards() const { return boards_; }
  QString boardsText() const { return boardsText_; }
  QVector<QPushButton*> relayButtons() const { return relayButtons_; }
  QString relayText() const { return relayText_; }
  QTableWidget* lightTable() const { return table_; }
  QSpinBox* relayBox(int light) const;
  QDoubleSpinBox* coordinate(int light, Column column) const;
  QPushButton* addLightButton() const { return addLight_; }
  QPushButton* removeLightButton() const { return removeLight_; }
  QSpinBox* settle() const { return settle_; }
  QSpinBox* watchdog() const { return watchdog_; }
  QDoubleSpinBox* aimDistance() const { return aimDistance_; }
  QPushButton* calibrateTimingButton() const { return calibrateTiming_; }
  SequencePanel* sequence() const { return sequence_; }

 public slots:
  void testSource();
  void findBoards();
  void testRelay(int relay);
  void addLight();
  void removeLight();

 signals:
  void sourceTested();
  void boardsFound();
  void relayTested();

 protected:
  void changeEvent(QEvent* event) override;

 private:
  void retranslate();
  void refresh();
  void rebuildTable(int rows);
  void rebuildRelayButtons();
  void edit(const QString& what, int mergeKey, const std::function<void(hw::CameraConfig&)>& change);
  void sourceKindChosen();
  void sourceDone();
  void boardsDone();
  bool hasCamera() const;
  const hw::CameraConfig& camera() const;
  void setText(QLabel* label, QString* store, const QString& text, bool error);

  QPointer<StationDocument> document_;
  int camera_ = -1;
  UsbFactory usb_;
  QFutureWatcher<SourceTest> sourceWatcher_;
  QFutureWatcher<RelayScan> boardsWatcher_;
  QFutureWatcher<QString> relayWatcher_;
  QFutureWatcher<TimingTest> timingWatcher_;
  QLabel* timingResult_ = nullptr;
  void timingDone();
  std::vector<hw::RelayBoardSummary> found_;
  QString sourceText_, boardsText_, relayText_;

  QGroupBox* sourceGroup_ = nullptr;
  QFormLayout* sourceForm_ = nullptr;
  QComboBox* sourceKind_ = nullptr;
  QComboBox* simScene_ = nullptr;
  QSpinBox* simSeed_ = nullptr;
  QSpinBox* usbIndex_ = nullptr;
  QLineEdit* location_ = nullptr;
  QPushButton* browse_ = nullptr;
  QDoubleSpinBox* fps_ = nullptr;
  QPushButton* testSource_ = nullptr;
  QLabel* sourceResult_ = nullptr;
  widgets::CameraView* preview_ = nullptr;

  QGroupBox* lightsGroup_ = nullptr;
  QComboBox* lightsKind_ = nullptr;
  QPushButton* findBoards_ = nullptr;
  QComboBox* boards_ = nullptr;
  QLabel* boardsResult_ = nullptr;
  QGridLayout* relayGrid_ = nullptr;
  QVector<QPushButton*> relayButtons_;
  QLabel* relayResult_ = nullptr;
  QTableWidget* table_ = nullptr;
  QPushButton* addLight_ = nullptr;
  QPushButton* removeLight_ = nullptr;

  QGroupBox* timingGroup_ = nullptr;
  QSpinBox* settle_ = nullptr;
  QSpinBox* watchdog_ = nullptr;
  QDoubleSpinBox* aimDistance_ = nullptr;
  QPushButton* calibrateTiming_ = nullptr;
  QLabel* problems_ = nullptr;

  SequencePanel* sequence_ = nullptr;
};

}  // namespace vigil::gui
