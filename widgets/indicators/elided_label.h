#pragma once
// A one-line label for texts of any length (a database path, a safety message, a patient's name): it
// never asks its window for more than a few characters of width, so a long text cannot make the window
// grow past the screen; what does not fit is elided (Qt::ElideMiddle keeps a path's file name,
// Qt::ElideRight a message's start), and the tooltip holds the full text. Plain and rich text both work:
// the markup of what stays (colour, bold) is kept.
//
// Threading: GUI thread only.

#include <QLabel>

#include <memory>

class QTextDocument;

namespace reachstim {

class ElidedLabel : public QLabel {
  Q_OBJECT
 public:
  // GUI thread.
  explicit ElidedLabel(Qt::TextElideMode mode, QWidget* parent = nullptr);
  ~ElidedLabel() override;

  // GUI thread. Hides QLabel::setText so the tooltip follows the text: call it through ElidedLabel.
  void setText(const QString& text);
  // GUI thread. The text as painted at the current width (plain, with "…" where it was cut).
  QString shownText() const;

  QSize minimumSizeHint() const override;

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  std::unique_ptr<QTextDocument> document() const;
  const QTextDocument& laidOut() const;

  Qt::TextElideMode mode_;
  // The document painted, kept until the text, the width or the font changes.
  mutable std::unique_ptr<QTextDocument> shown_;
  mutable QString shownText_;
  mutable int shownWidth_ = -1;
  mutable QFont shownFont_;
};

}  // namespace reachstim
