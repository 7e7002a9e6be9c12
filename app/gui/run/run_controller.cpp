// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/gui/run/run_controller.h"

#include <QMetaObject>
#include <QThread>

#include "viz/overlays_from_snapshot.h"
#include "viz/snapshot_scene.h"

namespace telltale::app {

RunController::RunController(QObject* parent) : QObject(parent) {
  qRegisterMetaType<coupling::Termination>("telltale::coupling::Termination");
}

RunController::~RunController() {
  cancel();
  if (thread_ != nullptr) thread_->wait();  // the runner stops within one step
}

bool RunController::running() const { return thread_ != nullptr && thread_->isRunning(); }

bool RunController::start(const coupling::Case& c, QString* error) {
  if (running()) {
    if (error != nullptr) *error = tr("A run is already going on; cancel it first.");
    return false;
  }
  std::shared_ptr<coupling::Runner> runner;
  try {
    runner = std::make_shared<coupling::Runner>(c);  // validates the case
  } catch (const std::exception& e) {
    if (error != nullptr) *error = QString::fromStdString(e.what());
    return false;
  }
  if (thread_ != nullptr) {
    thread_->wait();
    delete thread_;
  }
  {
    std::lock_guard<std::mutex> lock(history_mutex_);
    history_.clear();
  }
  mailbox_.take();  // drop a frame of the previous run not yet shown
  cancel_.reset();
  max_steps_ = c.coupling.max_steps;
  thread_ = QThread::create([this, runner] { work(runner); });
  thread_->setObjectName(QStringLiteral("telltale-run"));
  thread_->start();
  return true;
}

void RunController::cancel() { cancel_.request_cancel(); }

void RunController::work(std::shared_ptr<coupling::Runner> runner) {
  // Worker thread: the runner, the snapshot copies and the scene building all live here.
  const coupling::RunSummary summary = runner->run(
      [this](const coupling::StepRecord&, const coupling::Runner& r) { return on_step(r); }, &cancel_);
  const auto termination = summary.termination;
  const QString message = QString::fromStdString(summary.message);
  QMetaObject::invokeMethod(this, [this, termination, message] { emit finished(termination, message); },
                            Qt::QueuedConnection);
}

CallbackResult RunController::on_step(const coupling::Runner& runner) {
  auto frame = std::make_shared<RunFrame>();
  frame->snapshot = std::make_shared<const coupling::Snapshot>(runner.snapshot());
  frame->scene = viz::scene_from_snapshot(*frame->snapshot);
  frame->overlays = viz::overlays_from_snapshot(*frame->snapshot);
  {
    std::lock_guard<std::mutex> lock(history_mutex_);
    frame->index = static_cast<int>(history_.size());
    history_.push_back(frame);
  }
  // One queued notification at most; the GUI takes whatever is newest when it runs.
  if (mailbox_.post(frame)) QMetaObject::invokeMethod(this, &RunController::deliver, Qt::QueuedConnection);
  return CallbackResult::kContinue;
}

void RunController::deliver() {
  if (auto frame = mailbox_.take()) emit frame_ready(*frame);
}

int RunController::frame_count() const {
  std::lock_guard<std::mutex> lock(history_mutex_);
  return static_cast<int>(history_.size());
}

std::shared_ptr<const RunFrame> RunController::frame(int index) const {
  std::lock_guard<std::mutex> lock(history_mutex_);
  if (index < 0 || index >= static_cast<int>(history_.size())) return nullptr;
  return history_[static_cast<std::size_t>(index)];
}

std::vector<coupling::StepRecord> RunController::records() const {
  std::lock_guard<std::mutex> lock(history_mutex_);
  std::vector<coupling::StepRecord> out;
  out.reserve(history_.size());
  for (const auto& f : history_) out.push_back(f->snapshot->record);
  return out;
}

}  // namespace telltale::app
