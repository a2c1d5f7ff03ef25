// reachstim: the clinician's application.
#include "app/gui/main_window.h"

#include <QApplication>

int main(int argc, char** argv) {
  QApplication app(argc, argv);
  QApplication::setOrganizationName("ReachStim");
  QApplication::setApplicationName("ReachStim");
  reachstim::MainWindow window;
  window.show();
  return QApplication::exec();
}
