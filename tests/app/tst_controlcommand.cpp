#include "CliRun.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>
#include <complex>

using ssl::app::CommandLine;

namespace {

using Run = CliRun;

Run run(const QStringList &args)
{
    return runCli(args);
}

QJsonObject json(const Run &r)
{
    QJsonParseError e{};
    const QJsonDocument d = QJsonDocument::fromJson(r.out.toUtf8(), &e);
    if (e.error != QJsonParseError::NoError)
        qWarning() << "not JSON:" << r.out.left(200) << r.err;
    return d.object();
}

bool near(const QJsonValue &v, double expected, double tol)
{
    return v.isDouble() && std::abs(v.toDouble() - expected) <= tol;
}

} // namespace

class TestControlCommand : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void versionAndHelp()
    {
        Run r = run({"--version"});
        QCOMPARE(r.code, 0);
        QVERIFY(r.out.startsWith("ssl-station "));
        r = run({"--help"});
        QCOMPARE(r.code, 0);
        QVERIFY(r.out.contains("control"));
        r = run({"control", "--help"});
        QCOMPARE(r.code, 0);
        QVERIFY(r.out.contains("--kp-dis"));
        QVERIFY(r.out.contains("--csv"));
        QVERIFY(CommandLine().isHeadless({"ssl-station", "control"}));
        QVERIFY(!CommandLine().isHeadless({"ssl-station"}));
        QVERIFY(!CommandLine().isHeadless({"ssl-station", "-platform", "offscreen"}));
        QVERIFY(CommandLine().isHeadless({"ssl-station", "--bogus"})); // reported, not a window
        r = run({"--bogus"});
        QCOMPARE(r.code, 2);
        QVERIFY(r.err.contains("bogus"));
    }

    void defaultJson()
    {
        const Run r = run({"control", "--json"});
        QCOMPARE(r.code, 0);
        const QJsonObject o = json(r);
        for (const char *key : {"open_loop", "closed_loop", "step", "discrete", "jury_region", "plant"})
            QVERIFY2(o.contains(key), key);
        // Closed loop of eq. 3.23 with the consistent numbers: its poles must be the roots of
        // s³ + (4000 + b) s² + (4000 b + 2K) s + 105 K, b = 1/0.0465, K = 80·45/0.0465.
        const double b = 1.0 / 0.0465, k = 80.0 * 45.0 / 0.0465;
        const QJsonArray poles = o["closed_loop"].toObject()["poles"].toArray();
        QCOMPARE(poles.size(), 3);
        for (const QJsonValue &p : poles) {
            const std::complex<double> s(p.toArray()[0].toDouble(), p.toArray()[1].toDouble());
            const std::complex<double> v = ((s + (4000.0 + b)) * s + (4000.0 * b + 2.0 * k)) * s + 105.0 * k;
            QVERIFY2(std::abs(v) < 1e-6 * 105.0 * k, qPrintable(QString::number(std::abs(v))));
        }
        QVERIFY(near(o["closed_loop"].toObject()["zeros"].toArray()[0].toArray()[0], -52.5, 1e-9));
        QCOMPARE(o["open_loop"].toObject()["numerator"].toArray().size(), 2); // C·G = 0.9(2s + 105)/…
        const QJsonObject step = o["step"].toObject();
        for (const char *key : {"rise_time_s", "peak_time_s", "overshoot_pct", "settling_time_s", "steady_state"})
            QVERIFY2(step[key].isDouble(), key);
        QVERIFY(near(step["steady_state"], 200.0, 1e-9));
        const QJsonObject d = o["discrete"].toObject();
        QVERIFY(near(d["ts_s"], 0.002, 1e-15));
        QCOMPARE(d["stable"].toBool(), true);
        QCOMPARE(d["plant_den"].toArray().size(), 3); // exact second-order ZOH
        // Jury region of the first-order plant K(1−p)/(z−p), by hand:
        const double p = std::exp(-0.002 / 0.0465), bz = 0.9 * (1.0 - p);
        const QJsonObject j = o["jury_region"].toObject();
        QVERIFY(near(j["kp_min"], 0.0, 1e-12));
        QVERIFY(near(j["kd_min"], (p - 1.0) * 0.002 / bz, 1e-12));
        QVERIFY(near(j["kd_max_at_kp0"], (1.0 + p) * 0.002 / bz, 1e-12));
        QVERIFY(near(j["kd_max_slope"], -0.001, 1e-12));
    }

    void gainsOverrideTheFile()
    {
        // Ki far above the Routh bound 4468 + 4021.5·Kp: unstable, and the step figures are null.
        const QJsonObject o = json(run({"control", "--kp", "0.5", "--ki", "20000", "--json"}));
        QCOMPARE(o["closed_loop"].toObject()["stable"].toBool(), false);
        QVERIFY(o["step"].toObject()["overshoot_pct"].isNull());
        QCOMPARE(o["config"].toObject()["ki"].toDouble(), 20000.0);
        // Discrete gains outside the Jury region: Kd_dis below −Ts/K.
        const QJsonObject d = json(run({"control", "--kp-dis", "0.21", "--kd-dis", "-0.01", "--json"}));
        QCOMPARE(d["discrete"].toObject()["stable"].toBool(), false);
        bool outside = false;
        for (const QJsonValue &pv : d["discrete"].toObject()["poles"].toArray())
            outside = outside || std::hypot(pv.toArray()[0].toDouble(), pv.toArray()[1].toDouble()) > 1.0;
        QVERIFY(outside);
    }

    void fitFromCsv()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath("step.csv");
        QFile f(path);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("t_ms,hall_hz\n");
        for (int i = 0; i <= 300; ++i) {
            const double t = i * 0.001;
            const double y = t > 0.025 ? 540.0 * (1.0 - std::exp(-(t - 0.025) / 0.0215)) : 0.0;
            f.write(QByteArray::number(i) + "," + QByteArray::number(y, 'g', 10) + "\n");
        }
        f.close();
        const Run r = run({"control", "--csv", path, "--json"});
        QCOMPARE(r.code, 0);
        const QJsonObject fit = json(r)["fit"].toObject();
        QVERIFY(near(fit["gain"], 0.9, 1e-4));
        QVERIFY(near(fit["tau_s"], 0.0215, 5e-5));
        QVERIFY(near(fit["delay_s"], 0.025, 5e-5));
        QVERIFY(fit["rmse"].toDouble() < 0.1);
        QVERIFY(near(fit["rule_63pct"].toObject()["tau_s"], 0.0465, 5e-4)); // the thesis's rule lumps the delay in
        // Text mode shows the same.
        const Run text = run({"control", "--csv", path});
        QCOMPARE(text.code, 0);
        QVERIFY(text.out.contains("least squares"));
    }

    void badInputGivesClearErrors()
    {
        Run r = run({"control", "--kp", "abc"});
        QCOMPARE(r.code, 2);
        QVERIFY(r.err.contains("--kp needs a number"));
        r = run({"control", "--config", "/nonexistent.json"});
        QCOMPARE(r.code, 1);
        QVERIFY(r.err.contains("/nonexistent.json: cannot open"));
        r = run({"control", "--bogus"});
        QCOMPARE(r.code, 2);
        QVERIFY(r.err.contains("bogus"));
        r = run({"nonsense"});
        QCOMPARE(r.code, 2);
        QVERIFY(r.err.contains("unknown command"));

        QTemporaryDir dir;
        QFile bad(dir.filePath("bad.json"));
        QVERIFY(bad.open(QIODevice::WriteOnly));
        bad.write(R"({"format": "ssl-station wheel motor", "version": 1, "plant": {}, "controller": {}})");
        bad.close();
        r = run({"control", "--config", bad.fileName()});
        QCOMPARE(r.code, 1);
        QVERIFY2(r.err.contains("plant.actuator_gain_v_per_step: missing"), qPrintable(r.err));

        QFile flat(dir.filePath("flat.csv"));
        QVERIFY(flat.open(QIODevice::WriteOnly));
        for (int i = 0; i < 50; ++i)
            flat.write(QByteArray::number(i * 0.001) + ",5\n");
        flat.close();
        r = run({"control", "--csv", flat.fileName()});
        QCOMPARE(r.code, 1);
        QVERIFY2(r.err.contains("flat"), qPrintable(r.err));
    }

    void textReport()
    {
        const Run r = run({"control"});
        QCOMPARE(r.code, 0);
        QVERIFY(r.out.contains("Closed loop H(s)"));
        QVERIFY(r.out.contains("Jury region"));
        QVERIFY(r.out.contains("stable (Routh)      yes"));
    }
};

QTEST_GUILESS_MAIN(TestControlCommand)
#include "tst_controlcommand.moc"
