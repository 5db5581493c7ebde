#pragma once
// Runs the workbench's refresh (EditSession::refresh: compile, validate,
// style, render) on one worker thread, so that the window never waits for
// it (issue 14, "Responsiveness"). Each request gets a generation; a newer
// request cancels older work at the session's next stage, and only the
// newest result is delivered, on the thread that owns the worker.
#include "bifa/workbench/edit_session.h"

#include <QObject>
#include <QThread>

#include <atomic>
#include <memory>

namespace bifa::workbench {

// A refresh and the traces it showed (the trajectories pane draws them).
struct RefreshResult {
  Refresh refresh;
  engine::CharacterTraces traces;
};

class RefreshWorker : public QObject {
  Q_OBJECT

 public:
  explicit RefreshWorker(EditSession session, QObject* parent = nullptr);
  // Stops the thread after the refresh under way, if any.
  ~RefreshWorker() override;

  // Queues a refresh of `grid` showing `traces`; returns its generation.
  std::uint64_t request(grids::Grid grid, engine::CharacterTraces traces);
  // Queues gallery page `page` of row `rowId` (EditSession::gallery); a
  // newer gallery request supersedes it. The first one analyses the corpus.
  void requestGallery(grids::Grid grid, std::string rowId, int page);
  // Queues the grid's corpus report (EditSession::corpusReport).
  void requestCorpusReport(grids::Grid grid);
  // Queues the picture of a finding (EditSession::findingPicture).
  void requestFindingPicture(grids::Grid grid, validation::Finding finding);
  // The profiles every later request draws with (queued in order).
  void setProfiles(brush::ProfileSet profiles);
  // The style codes every later compile reads the grid against (queued in order).
  void setCodes(codes::StyleCodeList codes);
  // Queues a style code's preview and its fidelity (EditSession).
  void requestProfilePreview(grids::Grid grid, std::string code);
  void requestCodeFidelity(grids::Grid grid, std::string code);
  void requestPage(grids::Grid grid, std::string text, pipeline::PageOptions options);
  // Queues the ask queue for `labels` (EditSession::askQueue); a newer
  // request supersedes it.
  void requestAskQueue(std::vector<induction::Example> labels, std::size_t n);
  // True until the newest request of every kind has been delivered.
  [[nodiscard]] bool busy() const;
  // Processes events until the newest result is delivered or `timeoutMs`
  // passes; false on timeout. For --screenshot and the tests.
  bool waitIdle(int timeoutMs);

 signals:
  void refreshed(std::shared_ptr<const RefreshResult> result);
  void galleryReady(std::shared_ptr<const GalleryPage> page);
  void corpusReportReady(std::shared_ptr<const CorpusReport> report);
  void findingPictureReady(std::shared_ptr<const FindingPicture> picture);
  void profilePreviewReady(std::shared_ptr<const ProfilePreview> preview);
  void codeFidelityReady(std::shared_ptr<const CodeFidelity> fidelity);
  void pageReady(std::shared_ptr<const PageResult> page);
  void askQueueReady(std::shared_ptr<const AskQueue> queue);

 private:
  QThread m_thread;
  QObject* m_context;  // lives in m_thread: the queued requests run there
  std::unique_ptr<EditSession> m_session;  // used on m_thread only
  std::atomic<std::uint64_t> m_latest{0};
  std::uint64_t m_delivered = 0;
  // One channel per kind of side request: only its newest is computed and
  // delivered.
  struct Channel {
    std::atomic<std::uint64_t> latest{0};
    std::uint64_t delivered = 0;
  };
  template <typename Result, typename Job, typename Deliver>
  void post(Channel& channel, Job job, Deliver deliver);
  Channel m_gallery, m_corpus, m_finding, m_preview, m_fidelity, m_page, m_ask;
};

}  // namespace bifa::workbench
