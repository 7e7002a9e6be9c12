// SPDX-License-Identifier: GPL-3.0-or-later
// Background autosave of a Document: on a timer, if the project changed since the last
// copy, it is serialised on the GUI thread (a fast copy) and written atomically by a
// worker thread, so a large project never stalls the event loop. The copy lives in a
// separate file (Document::autosave_path) and is removed on save and on orderly exit.
#pragma once
#include <QObject>
#include <QSet>
#include <QString>
#include <QThreadPool>
#include <QTimer>

namespace telltale::gui {

class Document;

class Autosaver : public QObject {
  Q_OBJECT
 public:
  static constexpr int kDefaultInterval_ms = 60000;

  explicit Autosaver(Document* doc);
  ~Autosaver() override;

  /// 0 disables the timer.
  void set_interval_ms(int ms);
  int interval_ms() const { return timer_.isActive() ? timer_.interval() : 0; }
  /// Writes a copy now (in the background) if there is something unsaved.
  void save_now();
  /// Waits for the background writes (tests, shutdown).
  bool wait(int timeout_ms);
  /// Removes the autosave copy at `path` (after a save, at exit, when declined).
  void discard(const QString& path);
  /// Removes the copy at `path` only if this session wrote it or adopted it (adopt): a copy
  /// left by a crash that was not offered yet (another file's, the untitled one) stays.
  void discard_own(const QString& path);
  /// The copy at `path` is this session's from now on (it was offered: recovered).
  void adopt(const QString& path) { own_.insert(path); }
  bool owns(const QString& path) const { return own_.contains(path); }
  /// Marks the current project as needing a copy.
  void mark_changed() { pending_ = true; }

 signals:
  void written(const QString& path);
  void failed(const QString& message);

 private:
  Document* doc_;
  QTimer timer_;
  QThreadPool pool_;  // one thread: writes stay in order
  bool pending_ = false;
  QSet<QString> own_;  ///< copies written (or adopted) by this session
};

}  // namespace telltale::gui
