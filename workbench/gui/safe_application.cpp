#include "safe_application.h"

#include <cstdio>
#include <exception>
#include <new>

namespace bifa::workbench {

SafeApplication::SafeApplication(int& argc, char** argv) : QApplication(argc, argv) {}

bool SafeApplication::notify(QObject* receiver, QEvent* event) {
  try {
    return QApplication::notify(receiver, event);
  } catch (const std::bad_alloc&) {
    report(QStringLiteral("out of memory"));
  } catch (const std::exception& e) {
    report(QString::fromUtf8(e.what()));
  } catch (...) {
    report(QStringLiteral("an unknown exception"));
  }
  return false;
}

void SafeApplication::report(const QString& what) {
  ++m_errors;
  if (m_inHandler) return;
  m_inHandler = true;
  if (m_handler) m_handler(what);
  else std::fprintf(stderr, "bifa-workbench: internal error: %s\n", what.toUtf8().constData());
  m_inHandler = false;
}

}  // namespace bifa::workbench
