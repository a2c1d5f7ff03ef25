// reachstim-cli identify / design run as the engineers run them: JSON on stdout for good input, one
// line on stderr and exit code 2 for bad input. Step responses are simulated here, and the design is
// checked against the Diophantine equation (9) recomputed here from the printed polynomials.
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

#include "tests/support/cli_process.h"

#include <cmath>
#include <complex>
#include <vector>

namespace {

using Run = reachstim::testing::CliRun;
using reachstim::testing::runCli;

std::vector<double> numbers(const QJsonValue& v) {
  std::vector<double> out;
  for (const QJsonValue& x : v.toArray()) {
    out.push_back(x.toDouble(std::nan("")));
  }
  return out;
}

std::vector<double> conv(const std::vector<double>& a, const std::vector<double>& b) {
  std::vector<double> c(a.size() + b.size() - 1, 0.0);
  for (size_t i = 0; i < a.size(); ++i) {
    for (size_t j = 0; j < b.size(); ++j) {
      c[i + j] += a[i] * b[j];
    }
  }
  return c;
}

// Noise-free step 8.8 -> 11.2 uC into y(k) = 1.8 y(k-1) - 0.8125 y(k-2) + 0.004 u(k-delay), rest at 0.3 rad.
QByteArray stepCsv(int delay, bool flatCharge = false) {
  QByteArray csv = "charge_uC,theta_u_rad\n";
  std::vector<double> x;
  std::vector<double> u;
  for (int k = 0; k < 250; ++k) {
    u.push_back(k < 50 || flatCharge ? 8.8 : 11.2);
    const double x1 = k >= 1 ? x[k - 1] : 0.0, x2 = k >= 2 ? x[k - 2] : 0.0;
    const double du = k >= delay ? u[k - delay] - 8.8 : 0.0;
    x.push_back(1.8 * x1 - 0.8125 * x2 + 0.004 * du);
    csv += QByteArray::number(u[k], 'g', 17) + "," + QByteArray::number(0.3 + x[k], 'g', 17) + "\n";
  }
  return csv;
}

}  // namespace

class TstCliControl : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;

  QString write(const QString& name, const QByteArray& text) {
    const QString path = dir_.filePath(name);
    QFile f(path);
    f.open(QIODevice::WriteOnly);
    f.write(text);
    return path;
  }
  // Bad input: exit code 2, nothing on stdout, exactly one non-empty line on stderr.
  void expectBadInput(const QStringList& args, const char* mentions = nullptr) {
    const Run run = runCli(args);
    QCOMPARE(run.exitCode, 2);
    QVERIFY2(run.out.isEmpty(), run.out.constData());
    const QByteArray err = run.err.trimmed();
    QVERIFY(!err.isEmpty());
    QVERIFY2(!err.contains('\n'), run.err.constData());
    if (mentions) {
      QVERIFY2(err.contains(mentions), run.err.constData());
    }
  }

 private slots:
  void identifyRecoversTheSimulatedModel() {
    const Run run = runCli({"identify", "--step", write("step.csv", stepCsv(6))});
    QCOMPARE(run.exitCode, 0);
    const QJsonObject o = run.json();
    QVERIFY(std::abs(o["b0"].toDouble() - 0.004) < 1e-8);
    QVERIFY(std::abs(o["a1"].toDouble() + 1.8) < 1e-8);
    QVERIFY(std::abs(o["a2"].toDouble() - 0.8125) < 1e-8);
    QCOMPARE(o["delay"].toInt(), 6);
    QVERIFY(o["fit_percent"].toDouble() > 99.99);
    QVERIFY(o["fit_percent"].toDouble() <= 100.0);
  }

  void identifyTakesTheDelay() {
    const QString path = write("step3.csv", stepCsv(3));
    const Run right = runCli({"identify", "--step", path, "--delay", "3"});
    QCOMPARE(right.exitCode, 0);
    QCOMPARE(right.json()["delay"].toInt(), 3);
    QVERIFY(std::abs(right.json()["b0"].toDouble() - 0.004) < 1e-8);
    const Run wrong = runCli({"identify", "--step", path});  // default delay 6 cannot explain it
    QCOMPARE(wrong.exitCode, 0);
    QVERIFY(wrong.json()["fit_percent"].toDouble() < right.json()["fit_percent"].toDouble() - 1.0);
  }

  void identifyRefusesBadInput() {
    expectBadInput({"identify"}, "--step");
    expectBadInput({"identify", "--step", dir_.filePath("missing.csv")}, "missing.csv");
    expectBadInput({"identify", "--step", write("header.csv", "theta_u_rad,charge_uC\n1,2\n")}, "header");
    expectBadInput({"identify", "--step", write("cell.csv", "charge_uC,theta_u_rad\n1,abc\n")}, "line 2");
    expectBadInput({"identify", "--step", write("flat.csv", stepCsv(6, true))}, "excitation");
    expectBadInput({"identify", "--step", write("short.csv", "charge_uC,theta_u_rad\n1,0\n2,0.1\n")},
                   "short");
    const QString good = write("good.csv", stepCsv(6));
    expectBadInput({"identify", "--step", good, "--delay", "2.5"}, "--delay");
    expectBadInput({"identify", "--step", good, "--delay", "0"}, "--delay");
    expectBadInput({"identify", "--step", good, "--dealy", "3"}, "--dealy");
  }

  void designPrintsAConsistentController() {
    const double b0 = 0.004, a1 = -1.8, a2 = 0.8125;
    const Run run = runCli({"design", "--b0", "0.004", "--a1", "-1.8", "--a2", "0.8125"});
    QCOMPARE(run.exitCode, 0);
    const QJsonObject o = run.json();
    const auto rBar = numbers(o["R_bar"]), s = numbers(o["S"]), t = numbers(o["T"]);
    QCOMPARE(rBar.size(), size_t(6));
    QCOMPARE(s.size(), size_t(7));
    QCOMPARE(t.size(), size_t(7));
    const QJsonArray poles = o["closed_loop_poles"].toArray();
    QCOMPARE(poles.size(), 12);
    int atOrigin = 0;
    for (const QJsonValue& p : poles) {
      const QJsonArray reIm = p.toArray();
      QCOMPARE(reIm.size(), 2);
      const double r = std::hypot(reIm[0].toDouble(), reIm[1].toDouble());
      QVERIFY(r < 1.0);
      atOrigin += r == 0.0 ? 1 : 0;
    }
    QCOMPARE(atOrigin, 8);
    // (1 - q) R_bar A + S B with A = (q^2 + a1 q + a2) q^4, B = b0: monic, q^8 divides it, and its
    // q^4..q^0 part has the four non-zero printed poles as roots
    std::vector<double> acl = conv(conv({-1.0, 1.0}, rBar), {1.0, a1, a2, 0, 0, 0, 0});
    for (size_t i = 0; i < s.size(); ++i) {
      acl[acl.size() - s.size() + i] += b0 * s[i];
    }
    QCOMPARE(acl.size(), size_t(13));
    QVERIFY(std::abs(acl[0] - 1.0) < 1e-9);
    for (size_t i = 5; i < 13; ++i) {
      QVERIFY(std::abs(acl[i]) < 1e-9);
    }
    for (const QJsonValue& p : poles) {
      const std::complex<double> z(p.toArray()[0].toDouble(), p.toArray()[1].toDouble());
      if (z == 0.0) {
        continue;  // the eight at the origin: q^8 divides A_cl, checked above
      }
      std::complex<double> value = 0.0;
      for (size_t i = 0; i < 5; ++i) {
        value = value * z + acl[i];
      }
      QVERIFY(std::abs(value) < 1e-9);
    }
    // unity DC gain: T(1) B(1) / A_cl(1) = 1
    double t1 = 0.0, acl1 = 0.0;
    for (double c : t) {
      t1 += c;
    }
    for (double c : acl) {
      acl1 += c;
    }
    QVERIFY(std::abs(t1 * b0 / acl1 - 1.0) < 1e-9);
  }

  void designTakesTheSpec() {
    const Run slow = runCli({"design", "--b0", "0.004", "--a1", "-1.8", "--a2", "0.8125", "--tr1", "1.2"});
    const Run paper = runCli({"design", "--b0", "0.004", "--a1", "-1.8", "--a2", "0.8125"});
    QCOMPARE(slow.exitCode, 0);
    const auto radius = [](const Run& r) {
      const QJsonArray p = r.json()["closed_loop_poles"].toArray()[0].toArray();
      return std::hypot(p[0].toDouble(), p[1].toDouble());
    };
    QVERIFY(radius(slow) > radius(paper) + 0.05);  // a slower rise time puts A_cl1's poles nearer 1
  }

  void designRefusesBadInput() {
    expectBadInput({"design", "--a1", "-1.8", "--a2", "0.8125"}, "--b0");
    expectBadInput({"design", "--b0", "0", "--a1", "-1.8", "--a2", "0.8125"}, "b0");
    expectBadInput({"design", "--b0", "abc", "--a1", "-1.8", "--a2", "0.8125"}, "--b0");
    expectBadInput({"design", "--b0", "0.004", "--a1", "nan", "--a2", "0.8125"}, "--a1");
    expectBadInput({"design", "--b0", "0.004", "--a1", "-1.8", "--a2", "0.8125", "--tr1", "0"}, "rise");
    expectBadInput({"design", "--b0", "0.004", "--a1", "-1.8", "--a2", "0.8125", "--d2", "-1"}, "damping");
    expectBadInput({"design", "--b0", "0.004", "--a1", "-1.8", "--a2", "0.8125", "--speed", "2"}, "--speed");
  }
};

QTEST_GUILESS_MAIN(TstCliControl)
#include "tst_cli_control.moc"
