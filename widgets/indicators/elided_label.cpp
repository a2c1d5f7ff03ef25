#include "widgets/indicators/elided_label.h"

#include <QAbstractTextDocumentLayout>
#include <QPainter>
#include <QTextCursor>
#include <QTextDocument>

namespace reachstim {

namespace {

constexpr int kMinimumCharacters = 8;  // enough to see what the label is about; the tooltip has the rest
const QString kEllipsis = QStringLiteral("\u2026");

}  // namespace

ElidedLabel::ElidedLabel(Qt::TextElideMode mode, QWidget* parent) : QLabel(parent), mode_(mode) {
  setWordWrap(false);
  setSizePolicy(QSizePolicy::Preferred, QSizePolicy::Preferred);  // shrinks down to minimumSizeHint()
}

ElidedLabel::~ElidedLabel() = default;

void ElidedLabel::setText(const QString& text) {
  QLabel::setText(text);
  setToolTip(text);
}

QString ElidedLabel::shownText() const {
  return laidOut().toPlainText();
}

QSize ElidedLabel::minimumSizeHint() const {
  // The same for every text, empty or not: a label never widens its window by changing its text.
  return {fontMetrics().averageCharWidth() * kMinimumCharacters, QLabel::minimumSizeHint().height()};
}

void ElidedLabel::paintEvent(QPaintEvent* event) {
  QFrame::paintEvent(event);  // the frame, if any; the text is drawn below
  const QTextDocument& doc = laidOut();
  const QRect area = contentsRect();
  QPainter painter(this);
  painter.setClipRect(area);
  const double top = area.top() + (area.height() - doc.size().height()) / 2.0;  // centred, as QLabel does
  painter.translate(area.left(), top);
  QAbstractTextDocumentLayout::PaintContext context;
  context.palette = palette();
  context.palette.setColor(QPalette::Text, palette().color(foregroundRole()));  // style sheet colours too
  doc.documentLayout()->draw(&painter, context);
}

std::unique_ptr<QTextDocument> ElidedLabel::document() const {
  auto doc = std::make_unique<QTextDocument>();
  doc->setDocumentMargin(0);
  doc->setDefaultFont(font());
  QTextOption option = doc->defaultTextOption();
  option.setWrapMode(QTextOption::NoWrap);
  doc->setDefaultTextOption(option);
  const bool rich =
      textFormat() == Qt::RichText || (textFormat() == Qt::AutoText && Qt::mightBeRichText(text()));
  if (rich) {
    doc->setHtml(text());
  } else {
    doc->setPlainText(text());
  }
  return doc;
}

const QTextDocument& ElidedLabel::laidOut() const {
  const int width = contentsRect().width();
  if (shown_ && shownText_ == text() && shownWidth_ == width && shownFont_ == font()) {
    return *shown_;
  }
  shownText_ = text();
  shownWidth_ = width;
  shownFont_ = font();
  shown_ = document();
  if (shown_->idealWidth() <= width) {
    return *shown_;
  }
  // The most characters that fit with the ellipsis, found by bisection; each try cuts a fresh copy so
  // the markup of what stays is kept.
  const int length = shown_->characterCount() - 1;  // without the closing paragraph separator
  const auto cut = [&](int kept) {
    auto doc = document();
    const int head = mode_ == Qt::ElideLeft ? 0 : mode_ == Qt::ElideMiddle ? (kept + 1) / 2 : kept;
    QTextCursor cursor(doc.get());
    cursor.setPosition(head);
    cursor.setPosition(head + length - kept, QTextCursor::KeepAnchor);
    cursor.insertText(kEllipsis);
    return doc;
  };
  int lo = 0;
  int hi = length - 1;
  while (lo < hi) {
    const int mid = (lo + hi + 1) / 2;
    if (cut(mid)->idealWidth() <= width) {
      lo = mid;
    } else {
      hi = mid - 1;
    }
  }
  shown_ = cut(lo);
  return *shown_;
}

}  // namespace reachstim
