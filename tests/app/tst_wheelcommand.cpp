// `ssl-station wheel step|gains` on the built-in simulator (virtual time,
// firmware in the loop): the fit recovers overridden motor constants, the CSV
// and JSON outputs, gains verdicts, and clear errors for bad input.
#include "CliRun.h"

#include "loop/RobotWheelConfigFile.h"
#include "lti/StepCsv.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>

class TestWheelCommand : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void stepFitsTheOverriddenMotor()
    {
        QTemporaryDir dir;
        const QString csv = dir.filePath("step.csv");
        const CliRun r = runCommand("wheel", {"step", "--robot", "blue1", "--wheel", "2", "--duty", "300", "--duration",
                                              "0.5", "--motor-tau-ms", "80", "--motor-gain", "35", "--csv", csv,
                                              "--json"});
        QVERIFY2(r.code == 0, qPrintable(r.err + r.out));
        const QJsonObject o = QJsonDocument::fromJson(r.out.toUtf8()).object();
        QCOMPARE(o["state"].toString(), QString("done"));
        QCOMPARE(o["samples"].toArray().size(), 500);
        const QJsonObject fit = o["fit"].toObject();
        // K = 0.02 V/step × 35 Hz/V = 0.7 Hz/step, τ = 80 ms
        QVERIFY2(std::abs(fit["gain"].toDouble() / 0.7 - 1.0) < 0.05, qPrintable(r.out.left(400)));
        QVERIFY(std::abs(fit["tau_s"].toDouble() / 0.080 - 1.0) < 0.05);
        QVERIFY(fit.contains("delay_s") && fit.contains("rmse"));
        const ssl::lti::StepCsvRead back = ssl::lti::StepCsv::read(csv);
        QVERIFY2(back.series, qPrintable(back.error));
        QCOMPARE(back.series->size(), size_t(500));
        QCOMPARE(back.series->value.back(), o["samples"].toArray().last().toObject()["hall_hz"].toDouble());
    }

    void gainsAcceptedAndRejected()
    {
        QTemporaryDir dir;
        CliRun r = runCommand("wheel", {"gains", "--robot", "blue0", "--kp-dis", "0.1", "--kd-dis", "0.002", "--json",
                                        "--robot-config", dir.path()});
        QVERIFY2(r.code == 0, qPrintable(r.err + r.out));
        QJsonObject o = QJsonDocument::fromJson(r.out.toUtf8()).object();
        QVERIFY(o["accepted"].toBool());
        QVERIFY(o["station_jury_stable"].toBool());
        QVERIFY(o["gains_sequence"].toInt() > 0);
        QCOMPARE(o["gains_sequence"].toInt(), o["robots"].toArray()[0].toObject()["sent_sequence"].toInt());
        // the robot's file now holds them
        const auto file = ssl::loop::RobotWheelConfigFile::load(dir.filePath("blue0.json"));
        QVERIFY2(file.config, qPrintable(file.error));
        QCOMPARE(file.config->kdDis, 0.002);

        r = runCommand("wheel", {"gains", "--robot", "all", "--kp-dis", "0.1", "--kd-dis", "0.2", "--json"});
        QCOMPARE(r.code, 1);
        o = QJsonDocument::fromJson(r.out.toUtf8()).object();
        QVERIFY(!o["accepted"].toBool());
        QVERIFY(!o["station_jury_stable"].toBool());
        QCOMPARE(o["robots"].toArray().size(), 2);
        for (const auto v : o["robots"].toArray()) {
            QCOMPARE(v.toObject()["verdict"].toString(), QString("rejected"));
            QCOMPARE(v.toObject()["gains_sequence"].toInt(), 0);
        }
    }

    void badInput_data()
    {
        QTest::addColumn<QStringList>("args");
        QTest::addColumn<QString>("message");
        QTest::newRow("unknown robot") << QStringList{"step", "--robot", "blue3", "--wheel", "2", "--duty", "300"}
                                       << "not in the scenario";
        QTest::newRow("bad robot name") << QStringList{"step", "--robot", "green3", "--wheel", "2", "--duty", "300"}
                                        << "is not TEAMID";
        QTest::newRow("wheel 4") << QStringList{"step", "--robot", "blue0", "--wheel", "4", "--duty", "300"} << "--wheel";
        QTest::newRow("duty 601") << QStringList{"step", "--robot", "blue0", "--wheel", "1", "--duty", "601"} << "--duty";
        QTest::newRow("duty and setpoint")
            << QStringList{"step", "--robot", "blue0", "--wheel", "1", "--duty", "100", "--setpoint-hz", "100"} << "either";
        QTest::newRow("radio not lifted")
            << QStringList{"step", "--robot", "blue0", "--wheel", "1", "--duty", "100", "--sink", "radio:/dev/null"}
            << "--lifted";
        QTest::newRow("grsim sink") << QStringList{"gains", "--robot", "blue0", "--kp-dis", "0.1", "--kd-dis", "0.002",
                                                   "--sink", "grsim"}
                                    << "only radio";
        QTest::newRow("gains missing") << QStringList{"gains", "--robot", "blue0", "--kp-dis", "0.1"} << "--kd-dis";
        QTest::newRow("tau out of range")
            << QStringList{"step", "--robot", "blue0", "--wheel", "1", "--duty", "100", "--motor-tau-ms", "0"}
            << "--motor-tau-ms";
        QTest::newRow("unknown action") << QStringList{"spin"} << "unknown action";
    }
    void badInput()
    {
        QFETCH(QStringList, args);
        QFETCH(QString, message);
        const CliRun r = runCommand("wheel", args);
        QVERIFY2(r.code == 2, qPrintable(QString::number(r.code) + r.err));
        QVERIFY2(r.err.contains(message), qPrintable(r.err));
    }
};

QTEST_GUILESS_MAIN(TestWheelCommand)
#include "tst_wheelcommand.moc"
