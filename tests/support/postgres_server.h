#pragma once
// A real PostgreSQL server for a test: initdb into a fresh folder under /tmp, pg_ctl start on a free
// loopback port, a superuser `reachstim` with a password (TCP logins need it, so a wrong password is
// refused), stopped and removed by the destructor. The server refuses to run as root, so as root every
// server program runs as the `postgres` user (runuser) and the folder belongs to that user. A missing
// server (Debian package `postgresql`) makes start() fail with a message: the tests fail, never skip.
//
// Threads: the test's main thread. Not RT-safe: starts processes and waits for them.

#include <QDir>
#include <QProcess>
#include <QSqlDatabase>
#include <QSqlError>
#include <QSqlQuery>
#include <QString>
#include <QStringList>

#include <netinet/in.h>
#include <pwd.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>

namespace reachstim::testing {

class PostgresServer {
 public:
  static constexpr const char* kUser = "reachstim";
  static constexpr const char* kPassword = "s3cret-test";

  PostgresServer() = default;
  PostgresServer(const PostgresServer&) = delete;
  PostgresServer& operator=(const PostgresServer&) = delete;
  ~PostgresServer() {
    if (!folder_.isEmpty()) {
      stop();
      QDir(folder_).removeRecursively();
    }
  }

  // Makes the cluster and starts it; false with *error set when any step fails. Tests run without fsync
  // (faster on a loaded machine; nothing they check needs the disk); `durable` keeps the server's default.
  bool start(QString* error, bool durable = false) {
    durable_ = durable;
    const QString bin = binDir();
    if (!QFile::exists(bin + "/initdb") || !QFile::exists(bin + "/pg_ctl")) {
      *error = "no PostgreSQL server programs in " + bin + " (install the Debian package postgresql)";
      return false;
    }
    char pattern[] = "/tmp/reachstim-pg-XXXXXX";
    if (::mkdtemp(pattern) == nullptr) {
      *error = "cannot make a folder under /tmp";
      return false;
    }
    folder_ = QString::fromLocal8Bit(pattern);
    if (!writeFile(folder_ + "/pw", kPassword) || !handOver(folder_)) {
      *error = "cannot prepare " + folder_ + " for the server's user";
      return false;
    }
    port_ = freePort();
    if (!run(bin + "/initdb",
             {"-D", folder_ + "/data", "-U", kUser, "--pwfile", folder_ + "/pw", "--auth-host=scram-sha-256",
              "--auth-local=trust", "-E", "UTF8", "--locale=C.UTF-8", "--no-sync"},
             error)) {
      return false;
    }
    return startServer(error);
  }

  // Starts the stopped server again on the same port (a server restart mid-trial).
  bool startServer(QString* error) {
    const QString options =
        QString("-p %1 -c listen_addresses=127.0.0.1 -k %2 -c fsync=off").arg(port_).arg(folder_);
    return run(binDir() + "/pg_ctl",
               {"-D", folder_ + "/data", "-l", folder_ + "/log", "-o", options, "-w", "-t", "60", "start"},
               error);
  }

  // Fast shutdown: open connections are ended at once, as when a server goes away.
  bool stop() {
    QString ignored;
    return run(binDir() + "/pg_ctl", {"-D", folder_ + "/data", "-m", "fast", "-w", "stop"}, &ignored);
  }

  int port() const { return port_; }

  QString url(const QString& database, const QString& password = kPassword) const {
    return QString("postgresql://%1:%2@127.0.0.1:%3/%4").arg(kUser, password).arg(port_).arg(database);
  }

  // Creates an empty database; false with *error set when the server refuses.
  bool createDatabase(const QString& name, QString* error) {
    return sql("postgres", "CREATE DATABASE " + name, error);
  }

  // Runs one statement as the superuser in `database`.
  bool sql(const QString& database, const QString& statement, QString* error) {
    const QString connection = "postgres-server-admin";
    bool ok = false;
    {
      QSqlDatabase db = QSqlDatabase::addDatabase("QPSQL", connection);
      db.setHostName("127.0.0.1");
      db.setPort(port_);
      db.setUserName(kUser);
      db.setPassword(kPassword);
      db.setDatabaseName(database);
      if (!db.open()) {
        *error = db.lastError().text();
      } else {
        QSqlQuery query(db);
        ok = query.exec(statement);
        if (!ok) {
          *error = query.lastError().text();
        }
      }
    }
    QSqlDatabase::removeDatabase(connection);
    return ok;
  }

  QString log() const {
    QFile f(folder_ + "/log");
    return f.open(QIODevice::ReadOnly) ? QString::fromUtf8(f.readAll()) : QString();
  }

 private:
  static QString binDir() {
    const char* set = std::getenv("REACHSTIM_PG_BIN");
    return set != nullptr ? QString::fromLocal8Bit(set) : QString("/usr/lib/postgresql/15/bin");
  }

  static bool writeFile(const QString& path, const QByteArray& bytes) {
    QFile f(path);
    return f.open(QIODevice::WriteOnly) && f.write(bytes + "\n") == bytes.size() + 1;
  }

  // As root: the folder and what is in it belong to `postgres`, who runs the server.
  static bool handOver(const QString& folder) {
    if (::geteuid() != 0) {
      return true;
    }
    const passwd* pw = ::getpwnam("postgres");
    if (pw == nullptr) {
      return false;
    }
    for (const QString& path : {folder, folder + "/pw"}) {
      if (::chown(path.toLocal8Bit().constData(), pw->pw_uid, pw->pw_gid) != 0) {
        return false;
      }
    }
    return true;
  }

 public:
  // A loopback port nothing listens on (at the time of asking).
  static int freePortForTests() { return freePort(); }

 private:
  static int freePort() {
    const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    address.sin_port = 0;
    socklen_t length = sizeof address;
    int port = 0;
    if (::bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof address) == 0 &&
        ::getsockname(fd, reinterpret_cast<sockaddr*>(&address), &length) == 0) {
      port = ntohs(address.sin_port);
    }
    ::close(fd);
    return port;
  }

  static bool run(const QString& program, QStringList args, QString* error) {
    QProcess process;
    QString command = program;
    if (::geteuid() == 0) {
      args.prepend(program);
      args = QStringList{"-u", "postgres", "--"} + args;
      command = "runuser";
    }
    process.setProcessChannelMode(QProcess::MergedChannels);
    process.setWorkingDirectory("/tmp");  // the server's user may not enter the test's folder
    process.start(command, args);
    if (!process.waitForFinished(120000) || process.exitStatus() != QProcess::NormalExit ||
        process.exitCode() != 0) {
      *error = QFileInfo(program).fileName() + " failed: " + QString::fromLocal8Bit(process.readAll()) +
               process.errorString();
      return false;
    }
    return true;
  }

  QString folder_;
  int port_ = 0;
  bool durable_ = false;
};

}  // namespace reachstim::testing
