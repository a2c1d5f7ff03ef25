#include "app/storage/store_location.h"

#include "app/storage/database_file.h"

#include <QFileInfo>
#include <QUrl>

namespace reachstim::storage {

namespace {

bool hasServerScheme(const QUrl& url) {
  return url.scheme() == "postgresql" || url.scheme() == "postgres";
}

}  // namespace

bool isServerUrl(const QString& location) {
  return location.startsWith("postgresql://") || location.startsWith("postgres://");
}

Result<ServerAddress> parseServerUrl(const QString& text) {
  const QUrl url(text, QUrl::StrictMode);
  const auto fail = [&](const std::string& what) {
    return Error{"'" + displayLocation(text).toStdString() + "' is not a server address " +
                 "(postgresql://USER[:PASSWORD]@HOST[:PORT]/DBNAME): " + what};
  };
  if (!url.isValid() || !hasServerScheme(url)) {
    return fail("it cannot be read as a URL");
  }
  ServerAddress address;
  address.user = url.userName(QUrl::FullyDecoded);
  address.password = url.password(QUrl::FullyDecoded);
  address.host = url.host(QUrl::FullyDecoded);
  address.port = url.port(5432);
  address.database = url.path(QUrl::FullyDecoded).mid(1);
  if (address.user.isEmpty()) {
    return fail("no user");
  }
  if (address.host.isEmpty()) {
    return fail("no host");
  }
  if (address.database.isEmpty() || address.database.contains('/')) {
    return fail("no database name");
  }
  if (url.hasQuery() || url.hasFragment()) {
    return fail("options after '?' or '#' are not supported");
  }
  return address;
}

QString displayLocation(const QString& location) {
  if (!isServerUrl(location)) {
    return location;
  }
  QUrl url(location);
  if (!url.isValid()) {
    return "postgresql://(unreadable address)";
  }
  url.setPassword(QString());
  return url.toString();
}

QString absoluteLocation(const QString& location) {
  return isServerUrl(location) ? displayLocation(location) : QFileInfo(location).absoluteFilePath();
}

bool mayExist(const QString& location) {
  return isServerUrl(location) || QFileInfo(location).isFile();
}

bool mayWrite(const QString& location) {
  return isServerUrl(location) || checkWritable(location).ok();
}

}  // namespace reachstim::storage
