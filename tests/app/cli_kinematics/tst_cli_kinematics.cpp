// reachstim-cli fk / ik / calibrate, run as the engineers run them: JSON on stdout for good input, one
// line on stderr and exit code 2 for bad input. The expected values are computed here independently
// (hand-worked poses, and equation (1) rebuilt from Eigen's axis-angle rotations).
#include <Eigen/Geometry>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

#include "tests/support/cli_process.h"

#include <cmath>
#include <numbers>

namespace {

constexpr double kPi = std::numbers::pi;

using Run = reachstim::testing::CliRun;
using reachstim::testing::runCli;

Eigen::Matrix3d rotZ(double a) {
  return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()).toRotationMatrix();
}
Eigen::Matrix3d rotY(double a) {
  return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitY()).toRotationMatrix();
}
Eigen::Matrix3d rotX(double a) {
  return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitX()).toRotationMatrix();
}

// Equation (1) with R(theta, phi) = Rz(phi) Ry(-theta).
Eigen::Vector3d hand(double l_u, double l_f, double phi_f, const Eigen::Vector3d& q) {
  const Eigen::Matrix3d shoulder = rotZ(q[1]) * rotY(-q[0]);
  return -shoulder *
         (l_u * Eigen::Vector3d::UnitZ() + l_f * rotZ(phi_f) * rotY(-q[2]) * Eigen::Vector3d::UnitZ());
}

Eigen::Vector3d vec(const QJsonValue& v) {
  const QJsonArray a = v.toArray();
  return a.size() == 3 ? Eigen::Vector3d(a[0].toDouble(), a[1].toDouble(), a[2].toDouble())
                       : Eigen::Vector3d::Constant(std::nan(""));
}

}  // namespace

class TstCliKinematics : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;

  QString write(const QString& name, const QByteArray& text) {
    const QString path = dir_.filePath(name);
    QFile f(path);
    f.open(QIODevice::WriteOnly);
    f.write(text);
    return path;
  }
  QString simpleParams() {
    return write("simple.json",
                 R"({"l_u": 0.3, "l_f": 0.35, "phi_f": 0, "euler": [0, 0, 0], "t_k": [0, 0, 0]})");
  }
  // Bad input: exit code 2, nothing on stdout, exactly one non-empty line on stderr.
  void expectBadInput(const QStringList& args, const char* mentions = nullptr) {
    const Run run = runCli(args);
    QVERIFY2(run.exitCode == 2, qPrintable(args.join(' ') + " -> exit " + QString::number(run.exitCode)));
    QVERIFY2(run.out.isEmpty(), run.out.constData());
    QVERIFY2(run.err.endsWith('\n') && run.err.count('\n') == 1 && run.err.size() > 1, run.err.constData());
    if (mentions) {
      QVERIFY2(run.err.contains(mentions), run.err.constData());
    }
  }

 private slots:
  void fkOfHandWorkedPoses() {
    const QString params = simpleParams();
    Run down = runCli({"fk", "--params", params, "--angles", "0,0,0"});
    QCOMPARE(down.exitCode, 0);
    QVERIFY((vec(down.json()["position"]) - Eigen::Vector3d(0, 0, -0.65)).norm() < 1e-12);
    Run elbow = runCli({"fk", "--params", params, "--angles", QString("0,0,%1").arg(kPi / 2, 0, 'g', 17)});
    QCOMPARE(elbow.exitCode, 0);
    QVERIFY((vec(elbow.json()["position"]) - Eigen::Vector3d(0.35, 0, -0.3)).norm() < 1e-12);
    QVERIFY(elbow.err.isEmpty());
  }

  void ikOfAHandWorkedTarget() {
    // Upper arm down, forearm forward: elbow at 90 deg.
    Run run = runCli({"ik", "--params", simpleParams(), "--target", "0.35,0,-0.3"});
    QCOMPARE(run.exitCode, 0);
    QVERIFY((vec(run.json()["angles"]) - Eigen::Vector3d(0, 0, kPi / 2)).norm() < 1e-9);
  }

  void ikRefusesAnUnreachableTarget() {
    expectBadInput({"ik", "--params", simpleParams(), "--target", "1,0,0"}, "35.0 cm");
  }

  void calibrateRecoversKnownParametersAndFeedsFkAndIk() {
    const double l_u = 0.29, l_f = 0.37, phi_f = 0.15;
    const Eigen::Vector3d euler(1.7, 0.1, -1.6), t_k(1.2, 0.15, 0.25);
    const Eigen::Matrix3d r_k = rotZ(euler[0]) * rotY(euler[1]) * rotX(euler[2]);
    const double poses[12][3] = {{0.26, -0.79, 0.26}, {0.26, -0.79, 2.0},  {0.26, 0.52, 2.36},
                                 {0.52, 0.52, 1.31},  {0.79, 0.0, 0.61},   {1.05, -0.26, 0.96},
                                 {1.05, -0.79, 0.26}, {1.57, -0.79, 1.66}, {1.83, -0.79, 0.26},
                                 {1.83, -0.26, 0.61}, {1.57, 0.52, 1.31},  {1.57, 0.52, 0.26}};
    QByteArray csv = "theta_u,phi_u,theta_f,x_k,y_k,z_k\n";
    for (const auto& q : poses) {
      const Eigen::Vector3d p_k = r_k.transpose() * (hand(l_u, l_f, phi_f, {q[0], q[1], q[2]}) - t_k);
      csv += QString("%1,%2,%3,%4,%5,%6\n")
                 .arg(q[0])
                 .arg(q[1])
                 .arg(q[2])
                 .arg(p_k.x(), 0, 'g', 17)
                 .arg(p_k.y(), 0, 'g', 17)
                 .arg(p_k.z(), 0, 'g', 17)
                 .toUtf8();
    }
    Run run = runCli({"calibrate", "--poses", write("poses.csv", csv)});
    QVERIFY2(run.exitCode == 0, run.err.constData());
    const QJsonObject o = run.json();
    for (const char* key :
         {"l_u", "l_f", "phi_f", "euler", "R_k", "t_k", "rms_m", "std_error", "iterations"}) {
      QVERIFY2(o.contains(key), key);
    }
    QVERIFY(std::abs(o["l_u"].toDouble() - l_u) < 1e-7);
    QVERIFY(std::abs(o["l_f"].toDouble() - l_f) < 1e-7);
    QVERIFY(std::abs(o["phi_f"].toDouble() - phi_f) < 1e-7);
    QVERIFY((vec(o["euler"]) - euler).norm() < 1e-7);
    QVERIFY((vec(o["t_k"]) - t_k).norm() < 1e-7);
    const QJsonArray rk = o["R_k"].toArray();
    QCOMPARE(rk.size(), 9);
    for (int i = 0; i < 9; ++i) {
      QVERIFY(std::abs(rk[i].toDouble() - r_k(i / 3, i % 3)) < 1e-7);  // row-major
    }
    QVERIFY(o["rms_m"].toDouble() >= 0.0 && o["rms_m"].toDouble() < 1e-9);
    QCOMPARE(o["std_error"].toArray().size(), 9);
    QVERIFY(o["iterations"].isDouble() && o["iterations"].toInt() >= 1);

    // The calibrate output is what fk and ik read.
    const QString params = write("calibrated.json", run.out);
    const Eigen::Vector3d q(0.9, 0.2, 1.1);
    Run fk = runCli({"fk", "--params", params, "--angles", "0.9,0.2,1.1"});
    QCOMPARE(fk.exitCode, 0);
    const Eigen::Vector3d p = vec(fk.json()["position"]);
    QVERIFY((p - hand(l_u, l_f, phi_f, q)).norm() < 1e-7);
    Run ik =
        runCli({"ik", "--params", params, "--target",
                QString("%1,%2,%3").arg(p.x(), 0, 'g', 17).arg(p.y(), 0, 'g', 17).arg(p.z(), 0, 'g', 17)});
    QCOMPARE(ik.exitCode, 0);
    QVERIFY((vec(ik.json()["angles"]) - q).norm() < 1e-6);
  }

  void badInputGivesExitCode2AndOneLine() {
    const QString params = simpleParams();
    expectBadInput({"fk", "--params", params}, "--angles");
    expectBadInput({"fk", "--angles", "0,0,0"}, "--params");
    expectBadInput({"fk", "--params", params, "--angles", "0,0,0", "--bogus", "1"}, "--bogus");
    expectBadInput({"fk", "--params", params, "--angles", "nan,0,0"});
    expectBadInput({"fk", "--params", params, "--angles", "0,0"});
    expectBadInput({"fk", "--params", dir_.filePath("missing.json"), "--angles", "0,0,0"}, "missing.json");
    expectBadInput({"fk", "--params", write("bad.json", "{\"l_u\": 0.3,"), "--angles", "0,0,0"}, "JSON");
    expectBadInput({"fk", "--params",
                    write("nolf.json", R"({"l_u": 0.3, "phi_f": 0, "euler": [0,0,0], "t_k": [0,0,0]})"),
                    "--angles", "0,0,0"},
                   "l_f");
    expectBadInput(
        {"ik", "--params",
         write("text.json", R"({"l_u": "x", "l_f": 0.3, "phi_f": 0, "euler": [0,0,0], "t_k": [0,0,0]})"),
         "--target", "0.3,0,-0.3"},
        "l_u");
    expectBadInput(
        {"ik", "--params",
         write("negative.json", R"({"l_u": -0.3, "l_f": 0.3, "phi_f": 0, "euler": [0,0,0], "t_k": [0,0,0]})"),
         "--target", "0.3,0,-0.3"},
        "l_u");
    expectBadInput(
        {"ik", "--params",
         write("short.json", R"({"l_u": 0.3, "l_f": 0.3, "phi_f": 0, "euler": [0,0], "t_k": [0,0,0]})"),
         "--target", "0.3,0,-0.3"},
        "euler");
    expectBadInput({"ik", "--params", params, "--target", "inf,0,0"});
    expectBadInput({"ik", "--params", params}, "--target");
  }

  void calibrateRefusesBadPoseFiles() {
    const QByteArray header = "theta_u,phi_u,theta_f,x_k,y_k,z_k\n";
    QByteArray eight = header, same = header;
    for (int i = 0; i < 8; ++i) {
      eight += QString("%1,0.1,%2,0.1,0.2,1.5\n").arg(0.1 * i).arg(0.2 * i).toUtf8();
    }
    for (int i = 0; i < 12; ++i) {
      same += "0.5,0.1,1.0,0.1,0.2,1.5\n";
    }
    expectBadInput({"calibrate"}, "--poses");
    expectBadInput({"calibrate", "--poses", dir_.filePath("none.csv")}, "none.csv");
    expectBadInput({"calibrate", "--poses", write("eight.csv", eight)}, "at least 9");
    expectBadInput({"calibrate", "--poses", write("same.csv", same)}, "do not determine");
    expectBadInput({"calibrate", "--poses", write("header.csv", "a,b,c\n1,2,3\n")}, "header");
    expectBadInput({"calibrate", "--poses", write("nan.csv", header + "0.1,0.2,nan,0.1,0.2,1.5\n")},
                   "line 2");
    expectBadInput({"calibrate", "--poses", write("ok.csv", same), "--extra", "1"}, "--extra");
  }
};

QTEST_GUILESS_MAIN(TstCliKinematics)
#include "tst_cli_kinematics.moc"
