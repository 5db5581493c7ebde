#pragma once
// The workbench's QApplication: no exception ends the program. Qt does not
// carry exceptions through its event loop, so notify() is the one place to
// catch whatever an event handler throws (a bug: the libraries return
// diagnostics and do not throw). The handler is told, the event is dropped,
// and the loop goes on, so the open document survives and can be saved.
#include <QApplication>

#include <functional>

namespace bifa::workbench {

class SafeApplication : public QApplication {
 public:
  using ErrorHandler = std::function<void(const QString& what)>;

  SafeApplication(int& argc, char** argv);

  // Called once per escaped exception, with its what(). An exception thrown
  // while the handler runs (say, from a dialog's own events) is dropped
  // without calling it again. Without a handler the message goes to stderr.
  void setErrorHandler(ErrorHandler handler) { m_handler = std::move(handler); }
  int errorCount() const { return m_errors; }

  bool notify(QObject* receiver, QEvent* event) override;

 private:
  void report(const QString& what);

  ErrorHandler m_handler;
  bool m_inHandler = false;
  int m_errors = 0;
};

}  // namespace bifa::workbench
