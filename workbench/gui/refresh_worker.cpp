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
  for (Channel* c : {&m_gallery, &m_corpus, &m_finding, &m_preview, &m_fidelity, &m_page, &m_ask}) c->latest.store(~std::uint64_t(0));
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

template <typename Result, typename Job, typename Deliver>
void RefreshWorker::post(Channel& channel, Job job, Deliver deliver) {
  const std::uint64_t generation = ++channel.latest;
  QMetaObject::invokeMethod(
      m_context,
      [this, &channel, generation, job = std::move(job), deliver = std::move(deliver)]() mutable {
        if (channel.latest.load() > generation) return;  // a newer one is queued
        auto result = std::make_shared<const Result>(job(*m_session));
        QMetaObject::invokeMethod(
            this,
            [&channel, result, generation, deliver = std::move(deliver)] {
              if (generation != channel.latest.load()) return;
              channel.delivered = generation;
              deliver(result);
            },
            Qt::QueuedConnection);
      },
      Qt::QueuedConnection);
}

void RefreshWorker::requestGallery(grids::Grid grid, std::string rowId, int page) {
  post<GalleryPage>(
      m_gallery,
      [grid = std::move(grid), rowId = std::move(rowId), page](EditSession& s) { return s.gallery(grid, rowId, page); },
      [this](std::shared_ptr<const GalleryPage> r) { emit galleryReady(std::move(r)); });
}

void RefreshWorker::requestCorpusReport(grids::Grid grid) {
  post<CorpusReport>(
      m_corpus, [grid = std::move(grid)](EditSession& s) { return s.corpusReport(grid); },
      [this](std::shared_ptr<const CorpusReport> r) { emit corpusReportReady(std::move(r)); });
}

void RefreshWorker::requestFindingPicture(grids::Grid grid, validation::Finding finding) {
  post<FindingPicture>(
      m_finding,
      [grid = std::move(grid), finding = std::move(finding)](EditSession& s) { return s.findingPicture(grid, finding); },
      [this](std::shared_ptr<const FindingPicture> r) { emit findingPictureReady(std::move(r)); });
}

void RefreshWorker::setProfiles(brush::ProfileSet profiles) {
  QMetaObject::invokeMethod(
      m_context, [this, profiles = std::move(profiles)]() mutable { m_session->setProfiles(std::move(profiles)); },
      Qt::QueuedConnection);
}

void RefreshWorker::setCodes(codes::StyleCodeList codes) {
  QMetaObject::invokeMethod(
      m_context, [this, codes = std::move(codes)]() mutable { m_session->setCodes(std::move(codes)); },
      Qt::QueuedConnection);
}

void RefreshWorker::requestProfilePreview(grids::Grid grid, std::string code) {
  post<ProfilePreview>(
      m_preview, [grid = std::move(grid), code = std::move(code)](EditSession& s) { return s.profilePreview(grid, code); },
      [this](std::shared_ptr<const ProfilePreview> r) { emit profilePreviewReady(std::move(r)); });
}

void RefreshWorker::requestCodeFidelity(grids::Grid grid, std::string code) {
  post<CodeFidelity>(
      m_fidelity, [grid = std::move(grid), code = std::move(code)](EditSession& s) { return s.codeFidelity(grid, code); },
      [this](std::shared_ptr<const CodeFidelity> r) { emit codeFidelityReady(std::move(r)); });
}

void RefreshWorker::requestPage(grids::Grid grid, std::string text, pipeline::PageOptions options) {
  post<PageResult>(
      m_page,
      [grid = std::move(grid), text = std::move(text), options](EditSession& s) { return s.page(grid, text, options); },
      [this](std::shared_ptr<const PageResult> r) { emit pageReady(std::move(r)); });
}

void RefreshWorker::requestAskQueue(std::vector<induction::Example> labels, std::size_t n) {
  post<AskQueue>(
      m_ask, [labels = std::move(labels), n](EditSession& s) { return s.askQueue(labels, n); },
      [this](std::shared_ptr<const AskQueue> r) { emit askQueueReady(std::move(r)); });
}

bool RefreshWorker::busy() const {
  for (const Channel* c : {&m_gallery, &m_corpus, &m_finding, &m_preview, &m_fidelity, &m_page, &m_ask})
    if (c->delivered != c->latest.load()) return true;
  return m_delivered != m_latest.load();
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
