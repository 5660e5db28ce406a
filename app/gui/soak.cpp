#include "app/gui/soak.h"

#include <unistd.h>

#include <QTimer>
#include <fstream>
#include <iostream>
#include <memory>

#include "app/gui/main_window.h"
#include "widgets/timeline.h"

namespace glissade::gui {

long residentBytes() {
  long pages = 0, resident = 0;
  std::ifstream("/proc/self/statm") >> pages >> resident;
  return resident * sysconf(_SC_PAGESIZE);
}

void startSoak(MainWindow& w, int runs, std::function<void(bool)> done) {
  struct State {
    int run = 0;
    long first = 0;
    QMetaObject::Connection connection;
  };
  auto st = std::make_shared<State>();
  st->connection =
      QObject::connect(&w, &MainWindow::planFinished, &w, [&w, runs, st, done](bool ok) {
        if (!ok) {
          std::cout << "soak run " << st->run + 1 << "/" << runs
                    << ": the plan failed (see the log)\n";
          QObject::disconnect(st->connection);
          done(false);
          return;
        }
        w.timeline()->play();
        QTimer::singleShot(1000, &w, [&w, runs, st, done] {
          w.timeline()->pause();
          const long rss = residentBytes();
          if (++st->run == 1) st->first = rss;
          std::cout << "soak run " << st->run << "/" << runs << ": resident " << rss / 1048576.0
                    << " MB\n";
          if (st->run < runs) {
            w.plan();
            return;
          }
          QObject::disconnect(st->connection);
          std::cout << "soak: resident memory grew " << 100.0 * (rss - st->first) / st->first
                    << " % after the first run (" << st->first / 1048576.0 << " -> "
                    << rss / 1048576.0 << " MB)\n";
          done(true);
        });
      });
  w.plan();
}

}  // namespace glissade::gui
