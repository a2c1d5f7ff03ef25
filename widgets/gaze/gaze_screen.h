#pragma once
// The eye-tracker screen as the user sees it (Klauer et al. 2014, section 2.1): the table with its
// objects (a placeholder drawing until a camera image is set), the selectable targets of the current
// step, dwell progress on the target being looked at, the confirm/cancel step after every selection,
// START on the standby screen, GO/STOP questions, and the emergency icon, always in the top-left corner
// and selectable in every state.
//
// The decisions live in gaze::GazeSelection (engine/gaze); this widget draws its state and turns its
// intents into signals. Gaze comes from feedGaze() (a tracker backend, normalised coordinates) or, until
// one exists, from the mouse pointer: pointer moves, and a 50 Hz poll of the last pointer position (the
// eye keeps looking when the mouse does not move), feed the same detector. A click on the emergency
// icon stops too: a deliberate act by whoever holds the mouse.
//
// Threading: GUI thread only, every method.

#include "engine/gaze/gaze_selection.h"

#include <QImage>
#include <QList>
#include <QPointF>
#include <QRectF>
#include <QString>
#include <QWidget>

#include <functional>

class QTimer;

namespace reachstim {

class GazeScreen : public QWidget {
  Q_OBJECT
 public:
  // A workspace target: an object on the table, a body spot or an action. rect in normalised screen
  // coordinates (0..1, y down), inside gaze::kWorkspaceArea.
  struct Item {
    QString id;     // what targetChosen() carries ("cup")
    QString label;  // shown, already translated
    gaze::TargetKind kind = gaze::TargetKind::Object;
    QRectF rect;
  };
  // Seconds on a monotonic clock.
  using Clock = std::function<double()>;

  static constexpr int kPointerPollMs = 20;

  // GUI thread.
  explicit GazeScreen(QWidget* parent = nullptr);

  // GUI thread. Replaces the workspace targets; the fixed controls stay.
  void setWorkspace(const QList<Item>& items);
  // GUI thread. The shipped tasks' objects (cup, item, alarm button, body spot) and rest, placed on the
  // placeholder table.
  static QList<Item> placeholderWorkspace();
  // GUI thread. Dwell, emergency dwell, dispersion (normalised), blink bridging.
  void setSettings(const gaze::SelectionSettings& settings);
  // GUI thread. The camera's picture of the table; a null image brings back the placeholder.
  void setTableImage(const QImage& image);
  // GUI thread. Replaces the clock that stamps pointer samples (tests inject their own).
  void setClock(Clock clock);
  // GUI thread. Whether the mouse pointer is the gaze source (default true; off with a real tracker).
  void setPointerAsGaze(bool enabled);

  // GUI thread. Queries for the owner and tests.
  gaze::SelectionState state() const { return selection_.state(); }
  const gaze::GazeSelection& selection() const { return selection_; }
  // The target's rectangle in widget pixels; empty for unknown ids.
  QRect targetRect(const QString& id) const;
  QSize sizeHint() const override { return {1024, 640}; }

 public slots:
  // GUI thread. What the task wants from the user (see GazeSelection for the mapping).
  void showStandby();
  void showWorkspace();
  void showBusy(const QString& message = {});
  void askGoStop(const QString& question);
  // GUI thread. An emergency stop raised elsewhere; showStandby() after the therapist's reset.
  void showEmergencyStopped();
  // GUI thread. One sample from a gaze tracker, normalised screen coordinates.
  void feedGaze(double time_s, QPointF normalised, bool valid);
  // GUI thread. The eye tracker was lost: a selection awaiting confirmation is cancelled
  // (selectionCancelled), a dwell under way is forgotten (gaze::GazeSelection::trackerLost).
  void trackerLost();
  // GUI thread. Feeds the last pointer position (invalid when outside) at the clock's time; the poll
  // timer calls it.
  void pollPointer();

 signals:
  // START was selected and confirmed.
  void startRequested();
  // A workspace target was selected and confirmed.
  void targetChosen(const QString& id);
  // GO (true) or STOP (false) to the open question.
  void answered(bool go);
  // A pending selection was cancelled (its id; empty when the user left the workspace).
  void selectionCancelled(const QString& id);
  // The emergency icon was fixated (or clicked). Acts at once; no confirmation.
  void emergencyStopRequested();

 protected:
  void paintEvent(QPaintEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void leaveEvent(QEvent* event) override;

 private:
  void handle(const gaze::Intent& intent);
  void rebuildTargets();
  QRectF toPixels(const gaze::Rect& r) const;
  QString labelOf(const gaze::Target& target) const;
  QString promptText() const;
  void paintTable(QPainter& p) const;
  void paintTarget(QPainter& p, const gaze::Target& target) const;
  void paintDwell(QPainter& p, const gaze::Target& target) const;

  gaze::GazeSelection selection_;
  QList<Item> workspace_;
  QImage table_image_;
  Clock clock_;
  QTimer* poll_ = nullptr;
  bool pointer_as_gaze_ = true;
  bool pointer_inside_ = false;
  QPointF pointer_;  // widget pixels
  bool gaze_valid_ = false;
  QPointF gaze_;  // normalised, last valid sample
  QString busy_message_;
  QString question_;
};

}  // namespace reachstim
