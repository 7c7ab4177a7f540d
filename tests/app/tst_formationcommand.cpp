#include "CliRun.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QtTest>

using ssl::app::CommandLine;

namespace {
using Run = CliRun;

Run run(const QStringList &args)
{
    return runCommand(QStringLiteral("formation"), args);
}

QJsonObject byMethod(const QJsonArray &a, const QString &method)
{
    for (const auto &v : a)
        if (v.toObject()["method"].toString() == method)
            return v.toObject();
    return {};
}
} // namespace

class TestFormationCommand : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void oneMethodJson()
    {
        // 0, 1, 3 on the x axis: the best equally spaced line moves the middle robot 0.5 m
        // (second difference 1 ⇒ Σ|e| ≥ 1/2).
        const Run r = run({"--positions", "0,0; 1,0; 3,0", "--shape", "line", "--method", "optimal_spaced", "--json"});
        QCOMPARE(r.code, 0);
        const QJsonArray a = QJsonDocument::fromJson(r.out.toUtf8()).array();
        QCOMPARE(a.size(), 1);
        const QJsonObject o = a[0].toObject();
        QCOMPARE(o["method"].toString(), QString("optimal_spaced"));
        QVERIFY(std::abs(o["total_displacement"].toDouble() - 0.5) < 1e-6);
        QVERIFY(std::abs(o["max_displacement"].toDouble() - 0.5) < 1e-6);
        QVERIFY(std::abs(o["min_spacing"].toDouble() - 1.5) < 1e-6);
        QCOMPARE(o["targets"].toArray().size(), 3);
        QVERIFY(std::abs(o["targets"].toArray()[1].toArray()[0].toDouble() - 1.5) < 1e-6);
        QVERIFY(o.contains("time_us"));
    }

    void allMethods()
    {
        Run r = run({"--positions", "0,0;1,0.3;2,-0.2;3,0.1", "--method", "all", "--json"});
        QCOMPARE(r.code, 0);
        QJsonArray a = QJsonDocument::fromJson(r.out.toUtf8()).array();
        QCOMPARE(a.size(), 6);
        for (const char *m : {"heuristic", "brute_force", "least_squares", "exact", "optimal_spaced", "min_max"})
            QVERIFY2(!byMethod(a, m).isEmpty(), m);
        // The exact optimum of eq. 5.46 is never above the grid's.
        QVERIFY(byMethod(a, "exact")["total_displacement"].toDouble() <=
                byMethod(a, "brute_force")["total_displacement"].toDouble() + 1e-9);
        r = run({"--positions", "0,0;1,0.3;2,-0.2;3,0.1", "--shape", "circle", "--json"});
        QCOMPARE(r.code, 0);
        a = QJsonDocument::fromJson(r.out.toUtf8()).array();
        QCOMPARE(a.size(), 5);
        QVERIFY(byMethod(a, "least_squares").isEmpty());
        QVERIFY(run({"--positions", "0,0;1,0.3;2,-0.2"}).out.contains("optimal_spaced"));
        // A coarser grid can only be worse than (or equal to) the exact optimum of eq. 5.46.
        const auto total = [](const Run &x) {
            return QJsonDocument::fromJson(x.out.toUtf8()).array()[0].toObject()["total_displacement"].toDouble();
        };
        const QString pts = "0,0;1,0.3;2,-0.2;3,0.1";
        const Run coarse = run({"--positions", pts, "--method", "brute_force", "--grid-steps", "11", "--json"});
        const Run exact = run({"--positions", pts, "--method", "exact", "--json"});
        QCOMPARE(coarse.code, 0);
        QVERIFY(total(coarse) >= total(exact) - 1e-9);
    }

    void builtInTemplate()
    {
        // Robots standing exactly on the wedge template (shifted): nobody needs to move.
        const Run r = run({"--positions", "1,1;0.788,1.212;0.576,1.424;0.788,0.788;0.576,0.576", "--shape",
                           "template:wedge-5", "--method", "optimal_spaced", "--json"});
        QCOMPARE(r.code, 0);
        const QJsonObject o = QJsonDocument::fromJson(r.out.toUtf8()).array()[0].toObject();
        QVERIFY2(o["total_displacement"].toDouble() < 1e-6, qPrintable(r.out));
    }

    void thesisReport()
    {
        Run r = run({"--report", "thesis"});
        QCOMPARE(r.code, 0);
        QVERIFY(r.out.contains("Table 5.3"));
        QVERIFY(r.out.contains("Table 5.4"));
        QVERIFY(r.out.contains("427.2"));
        r = run({"--report", "thesis", "--json"});
        QCOMPARE(r.code, 0);
        const QJsonObject o = QJsonDocument::fromJson(r.out.toUtf8()).object();
        const QJsonArray line = o["line"].toArray(), circle = o["circle"].toArray();
        // Derived by hand from Table 5.2 (see tests/engine/ai/tst_formation_thesis.cpp).
        QVERIFY(std::abs(byMethod(line, "heuristic")["total_displacement"].toDouble() - 427.1595) < 1e-3);
        QCOMPARE(byMethod(line, "heuristic")["thesis_total_displacement"].toDouble(), 427.0);
        QVERIFY(std::abs(byMethod(line, "least_squares")["total_displacement"].toDouble() - 309.4234) < 1e-3);
        QVERIFY(std::abs(byMethod(line, "exact")["total_displacement"].toDouble() - 298.9104) < 1e-3);
        QVERIFY(std::abs(byMethod(circle, "heuristic")["total_displacement"].toDouble() - 881.47) < 0.01);
        QCOMPARE(byMethod(circle, "brute_force")["thesis_time_ms"].toDouble(), 22800.0);
        QVERIFY(byMethod(circle, "exact")["total_displacement"].toDouble() < 434.0);
    }

    void badInput()
    {
        Run r = run({"--positions", "0,0", "--json"});
        QCOMPARE(r.code, 1);
        QVERIFY(r.err.contains("at least 2"));
        r = run({"--positions", "0,0;1,1", "--shape", "circle"});
        QCOMPARE(r.code, 1);
        QVERIFY(r.err.contains("at least 3"));
        r = run({"--positions", "0,0;1,1;0,0"});
        QCOMPARE(r.code, 1);
        QVERIFY(r.err.contains("same position"));
        r = run({"--positions", "0,0;1,inf"});
        QCOMPARE(r.code, 1);
        QVERIFY(r.err.contains("non-finite"));
        r = run({"--positions", "0,0;x,1"});
        QCOMPARE(r.code, 2);
        QVERIFY(r.err.contains("--positions"));
        r = run({"--positions", "0,0;1,1;2,0", "--shape", "circle", "--method", "least_squares"});
        QCOMPARE(r.code, 2);
        QVERIFY(r.err.contains("least_squares"));
        QCOMPARE(run({"--positions", "0,0;1,1", "--shape", "square"}).code, 2);
        QCOMPARE(run({"--positions", "0,0;1,1", "--min-spacing", "-1"}).code, 2);
        QCOMPARE(run({"--report", "other"}).code, 2);
        QCOMPARE(run({"--positions", "0,0;1,1", "--grid-steps", "1"}).code, 2);
        QCOMPARE(run({}).code, 2);
        r = run({"--positions", "0,0;1,1", "--shape", "template:/nonexistent/t.json"});
        QCOMPARE(r.code, 1);
        QVERIFY(r.err.contains("cannot open"));
        QTemporaryDir dir;
        const QString path = dir.filePath("t.json");
        QFile f(path);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(R"({"format": "ssl-station formation template", "version": 1, "name": "x", "description": "",
                    "points_m": [[0, 0], [1]], "scaling": true})");
        f.close();
        r = run({"--positions", "0,0;1,1", "--shape", "template:" + path});
        QCOMPARE(r.code, 1);
        QVERIFY2(r.err.contains("points_m[1]"), qPrintable(r.err));
    }
};

QTEST_GUILESS_MAIN(TestFormationCommand)
#include "tst_formationcommand.moc"
