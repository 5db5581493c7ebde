#include "refresh_worker.h"

#include <QCoreApplication>
#include <QElapsedTimer>

namespace bifa::workbench {

RefreshWorker::RefreshWorker(EditSession session, QObject* parent)
    : QObject(parent), m_context(new QObject), m_session(std::make_unique<EditSession>(std::move(session))) {
  m_thread.setObjectName(QStringLiteral("bifa-refresh"));
  m_context->moveToThread(&m_thread);
  connect(&m_thread, &QThread::finished, m_context, &QObject::deleteLater);
  m_thread.start();
}

RefreshWorker::~RefreshWorker() {
  m_latest.store(~std::uint64_t(0));  // cancels the refresh under way at its next stage
  m_galleryLatest.store(~std::uint64_t(0));
  m_thread.quit();
  m_thread.wait();
}

std::uint64_t RefreshWorker::request(grids::Grid grid, engine::CharacterTraces traces) {
  const std::uint64_t generation = ++m_latest;
  QMetaObject::invokeMethod(
      m_context,
      [this, generation, grid = std::move(grid), traces = std::move(traces)]() mutable {
        // A newer request is queued behind this one: skip straight to it.
        if (m_latest.load() > generation) return;
        auto result = std::make_shared<RefreshResult>();
        result->refresh = m_session->refresh(grid, traces, generation, &m_latest);
        if (result->refresh.cancelled) return;
        result->traces = std::move(traces);
        QMetaObject::invokeMethod(
            this,
            [this, result] {
              if (result->refresh.generation != m_latest.load()) return;  // superseded meanwhile
              m_delivered = result->refresh.generation;
              emit refreshed(result);
            },
            Qt::QueuedConnection);
      },
      Qt::QueuedConnection);
  return generation;
}

void RefreshWorker::requestGallery(grids::Grid grid, std::string rowId, int page) {
  const std::uint64_t generation = ++m_galleryLatest;
  QMetaObject::invokeMethod(
      m_context,
      [this, generation, grid = std::move(grid), rowId = std::move(rowId), page] {
        if (m_galleryLatest.load() > generation) return;
        auto result = std::make_shared<GalleryPage>(m_session->gallery(grid, rowId, page));
        QMetaObject::invokeMethod(
            this,
            [this, result, generation] {
              if (generation != m_galleryLatest.load()) return;
              m_galleryDelivered = generation;
              emit galleryReady(result);
            },
            Qt::QueuedConnection);
      },
      Qt::QueuedConnection);
}

bool RefreshWorker::waitIdle(int timeoutMs) {
  QElapsedTimer timer;
  timer.start();
  while (busy()) {
    if (timer.elapsed() > timeoutMs) return false;
    QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
    QThread::msleep(1);
  }
  return true;
}

}  // namespace bifa::workbench
