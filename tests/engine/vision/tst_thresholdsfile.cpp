// Colour thresholds file: round trip, the built-in default, and every
// validation error naming its class and field.
#include "vision/ThresholdsFile.h"

#include <QTemporaryDir>
#include <QtTest>

using namespace ssl::vision;

namespace {

QByteArray doc(const QString &classesJson, const QString &extraTop = {})
{
    return QStringLiteral("{\"format\": \"ssl-station colour thresholds\", \"version\": 1, %1 \"classes\": [%2]}")
        .arg(extraTop, classesJson)
        .toUtf8();
}

QString cls(const QString &name, const QString &override = {})
{
    QString base = QStringLiteral("\"name\": \"%1\", \"y\": [10, 200], \"cr\": [20, 120], \"cb\": [30, 230],\n        \"min_area_px\": 4, \"max_area_px\": 900, \"display\": \"#ff8000\"")
                       .arg(name);
    return QStringLiteral("{%1%2}").arg(base, override.isEmpty() ? QString() : QStringLiteral(", ") + override);
}

} // namespace

class TstThresholdsFile : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void defaultFileHasTheIssuesClasses()
    {
        const ThresholdsLoad load = ThresholdsFile::load(ThresholdsFile::defaultPath());
        QVERIFY2(load.thresholds, qPrintable(load.error));
        for (const char *n : {"orange", "blue", "yellow", "pink", "green", "purple"})
            QVERIFY2(load.thresholds->indexOf(QLatin1String(n)) >= 0, n);
    }

    void roundTrip()
    {
        ColorThresholds t;
        ColorClass a;
        a.name = QStringLiteral("orange");
        a.low = {{1, 2, 3}};
        a.high = {{250, 251, 252}};
        a.minArea_px = 7;
        a.maxArea_px = 1234;
        a.displayRgb = {{0x12, 0xab, 0xff}};
        ColorClass b;
        b.name = QStringLiteral("my-team_2");
        b.low = {{0, 0, 0}};
        b.high = {{255, 255, 255}};
        t.classes = {a, b};
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("t.json"));
        QCOMPARE(ThresholdsFile::save(t, path), QString());
        const ThresholdsLoad back = ThresholdsFile::load(path);
        QVERIFY2(back.thresholds, qPrintable(back.error));
        QVERIFY(*back.thresholds == t);
        QCOMPARE(back.thresholds->classes[0].displayRgb[1], std::uint8_t(0xab));
    }

    void validationErrors_data()
    {
        QTest::addColumn<QByteArray>("json");
        QTest::addColumn<QString>("expected");
        QTest::newRow("not json") << QByteArray("{") << "invalid JSON at line 1";
        QTest::newRow("not object") << QByteArray("[]") << "must be a JSON object";
        QTest::newRow("unknown top key") << doc(cls("a"), "\"extra\": 1,") << "extra: unknown key";
        QTest::newRow("bad format")
            << QByteArray("{\"format\": \"x\", \"version\": 1, \"classes\": []}") << "format: must be";
        QTest::newRow("bad version")
            << QByteArray("{\"format\": \"ssl-station colour thresholds\", \"version\": 2, \"classes\": []}")
            << "version: 2 is not supported";
        QTest::newRow("missing classes")
            << QByteArray("{\"format\": \"ssl-station colour thresholds\", \"version\": 1}") << "classes: missing";
        QTest::newRow("classes not array")
            << QByteArray("{\"format\": \"ssl-station colour thresholds\", \"version\": 1, \"classes\": {}}")
            << "classes: must be an array";
        QTest::newRow("no classes") << doc(QString()) << "classes: must hold 1 to 32 classes (has 0)";
        QStringList many;
        for (int i = 0; i < 33; ++i)
            many << cls(QStringLiteral("c%1").arg(i));
        QTest::newRow("too many") << doc(many.join(',')) << "must hold 1 to 32 classes (has 33)";
        QTest::newRow("class not object") << doc("3") << "classes[0]: must be an object";
        QTest::newRow("unknown class key") << doc(cls("ball", "\"u\": [0, 1]")) << "classes[0] (ball).u: unknown key";
        QTest::newRow("missing name")
            << doc("{\"y\": [0, 1], \"cr\": [0, 1], \"cb\": [0, 1], \"min_area_px\": 1, \"max_area_px\": 2, \"display\": \"#000000\"}")
            << "classes[0].name: missing";
        QTest::newRow("bad name") << doc(cls("a b")) << "classes[0] (a b).name: \"a b\" must be";
        QTest::newRow("duplicate name") << doc(cls("ball") + "," + cls("ball")) << "classes[1] (ball).name: \"ball\" is used";
        QTest::newRow("missing cr")
            << doc("{\"name\": \"k\", \"y\": [0, 1], \"cb\": [0, 1], \"min_area_px\": 1, \"max_area_px\": 2, \"display\": \"#000000\"}")
            << "classes[0] (k).cr: missing";
        QTest::newRow("range not array") << doc(cls("k").replace("\"y\": [10, 200]", "\"y\": 5")) << "(k).y: must be an array [low, high]";
        QTest::newRow("range wrong size") << doc(cls("k").replace("\"cb\": [30, 230]", "\"cb\": [1, 2, 3]")) << "(k).cb: must be an array";
        QTest::newRow("range above 255") << doc(cls("k").replace("[20, 120]", "[20, 256]")) << "(k).cr: high must be a whole number 0–255";
        QTest::newRow("range negative") << doc(cls("k").replace("[10, 200]", "[-1, 200]")) << "(k).y: low must be a whole number";
        QTest::newRow("range fraction") << doc(cls("k").replace("[10, 200]", "[10.5, 200]")) << "(k).y: low must be a whole number";
        QTest::newRow("range string") << doc(cls("k").replace("[10, 200]", "[\"10\", 200]")) << "(k).y: low must be";
        QTest::newRow("low above high") << doc(cls("k").replace("[30, 230]", "[231, 230]")) << "(k).cb: low 231 is above high 230";
        QTest::newRow("min area zero") << doc(cls("k").replace("\"min_area_px\": 4", "\"min_area_px\": 0")) << "(k).min_area_px: 0 is out of range";
        QTest::newRow("max below min") << doc(cls("k").replace("\"max_area_px\": 900", "\"max_area_px\": 3")) << "(k).max_area_px: 3 is below min_area_px 4";
        QTest::newRow("area not number") << doc(cls("k").replace("\"max_area_px\": 900", "\"max_area_px\": \"big\"")) << "(k).max_area_px: must be a number";
        QTest::newRow("bad display") << doc(cls("k").replace("#ff8000", "orange")) << "(k).display: \"orange\" must look like #ff8000";
        QTest::newRow("second class named") << doc(cls("ok") + "," + cls("bad").replace("[10, 200]", "[10, 300]")) << "classes[1] (bad).y";
    }
    void validationErrors()
    {
        QFETCH(QByteArray, json);
        QFETCH(QString, expected);
        const ThresholdsLoad load = ThresholdsFile::parse(json, QStringLiteral("t.json"));
        QVERIFY(!load.thresholds);
        QVERIFY2(load.error.startsWith(QStringLiteral("t.json: ")), qPrintable(load.error));
        QVERIFY2(load.error.contains(expected), qPrintable(load.error));
    }

    void missingFileIsNamed()
    {
        const ThresholdsLoad load = ThresholdsFile::load(QStringLiteral("/nonexistent/t.json"));
        QVERIFY(!load.thresholds);
        QVERIFY(load.error.contains(QStringLiteral("/nonexistent/t.json")));
    }

    void widenAndExclude()
    {
        ColorClass c;
        c.low = {{100, 100, 100}};
        c.high = {{120, 120, 120}};
        c.widen(90, 130, 110);
        QCOMPARE(int(c.low[0]), 90);
        QCOMPARE(int(c.high[1]), 130);
        QCOMPARE(int(c.low[2]), 100);
        QVERIFY(c.contains(90, 130, 110));
        // 118 is 2 from Y's top (the nearest face): Y's high moves to 117.
        c.exclude(118, 110, 110);
        QVERIFY(!c.contains(118, 110, 110));
        QCOMPARE(int(c.high[0]), 117);
        QCOMPARE(int(c.low[1]), 100); // the other faces stay
        ColorClass empty;
        empty.low = {{255, 255, 255}};
        empty.high = {{0, 0, 0}};
        QVERIFY(empty.isEmpty());
        empty.widen(5, 6, 7);
        QVERIFY(empty.contains(5, 6, 7));
        QVERIFY(!empty.contains(5, 6, 8));
    }
};

QTEST_GUILESS_MAIN(TstThresholdsFile)
#include "tst_thresholdsfile.moc"
