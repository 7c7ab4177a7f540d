// Vision config file: the built-in default equals VisionConfig's defaults,
// round trip, and errors naming the field.
#include "SourceDir.h"
#include "vision/VisionConfigFile.h"

#include <QtTest>

using namespace ssl;
using namespace ssl::vision;

class TstVisionConfigFile : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void defaultMatchesTheStruct()
    {
        const VisionConfigLoad l = VisionConfigFile::load(VisionConfigFile::defaultPath());
        QVERIFY2(l.config, qPrintable(l.error));
        const VisionConfig d;
        QVERIFY(l.config->blueScheme == d.blueScheme && l.config->yellowScheme == d.yellowScheme);
        QCOMPARE(l.config->robotHeight_m, d.robotHeight_m);
        QCOMPARE(l.config->minAreaRatio, d.minAreaRatio);
        QCOMPARE(l.config->markerTolerance_m, d.markerTolerance_m);
        QCOMPARE(l.config->morphology, d.morphology);
        // The built-in file has no online-update keys: off, as the struct.
        QVERIFY(!l.config->onlineColorUpdate);
        QCOMPARE(l.config->onlineUpdateEvery_frames, d.onlineUpdateEvery_frames);
        QVERIFY(!l.config->autoExposure); // nor the auto-exposure key
    }

    void roundTrip()
    {
        VisionConfig c;
        c.blueScheme = PatternScheme::Thesis;
        c.thesisBlueId = 7;
        c.robotHeight_m = 0.14;
        c.morphology = true;
        c.onlineColorUpdate = true;
        c.onlineUpdateEvery_frames = 12;
        c.autoExposure = true;
        const VisionConfigLoad l = VisionConfigFile::parse(VisionConfigFile::serialize(c), QStringLiteral("v.json"));
        QVERIFY2(l.config, qPrintable(l.error));
        QVERIFY(l.config->blueScheme == PatternScheme::Thesis);
        QVERIFY(l.config->yellowScheme == PatternScheme::SslStandard);
        QCOMPARE(l.config->thesisBlueId, 7);
        QCOMPARE(l.config->robotHeight_m, 0.14);
        QVERIFY(l.config->morphology);
        QVERIFY(l.config->onlineColorUpdate);
        QCOMPARE(l.config->onlineUpdateEvery_frames, 12);
        QVERIFY(l.config->autoExposure);
    }

    void errors_data()
    {
        QTest::addColumn<QByteArray>("from");
        QTest::addColumn<QByteArray>("to");
        QTest::addColumn<QString>("expected");
        QTest::newRow("pattern") << QByteArray("\"ssl\"") << QByteArray("\"ssl2010\"") << "teams.blue.pattern: \"ssl2010\" must be";
        QTest::newRow("unknown team key") << QByteArray("\"thesis_id\"") << QByteArray("\"id\"") << "teams.blue.id: unknown key";
        QTest::newRow("height") << QByteArray("\"robot_height_m\": 0.15") << QByteArray("\"robot_height_m\": 0") << "robot_height_m: 0 is out of range";
        QTest::newRow("window") << QByteArray("\"thesis_front_max_m\": 0.08") << QByteArray("\"thesis_front_max_m\": 0.02") << "thesis_front_max_m: must be above";
        QTest::newRow("bool") << QByteArray("\"morphology\": false") << QByteArray("\"morphology\": 0") << "morphology: must be true or false";
        QTest::newRow("online bool") << QByteArray("\"morphology\": false") << QByteArray("\"morphology\": false, \"online_color_update\": 1")
                                     << "online_color_update: must be true or false";
        QTest::newRow("online every") << QByteArray("\"morphology\": false") << QByteArray("\"morphology\": false, \"online_update_every_frames\": 0")
                                      << "online_update_every_frames: 0 is out of range";
        QTest::newRow("exposure bool") << QByteArray("\"morphology\": false") << QByteArray("\"morphology\": false, \"auto_exposure\": \"yes\"")
                                       << "auto_exposure: must be true or false";
        QTest::newRow("unknown") << QByteArray("\"morphology\": false") << QByteArray("\"morphology\": false, \"x\": 1") << "x: unknown key";
    }
    void errors()
    {
        QFETCH(QByteArray, from);
        QFETCH(QByteArray, to);
        QFETCH(QString, expected);
        QFile f(QStringLiteral(SSL_SOURCE_DIR "/resources/vision/vision.json"));
        QVERIFY(f.open(QIODevice::ReadOnly));
        QByteArray text = f.readAll();
        const int at = text.indexOf(from);
        QVERIFY(at >= 0);
        text.replace(at, from.size(), to);
        const VisionConfigLoad l = VisionConfigFile::parse(text, QStringLiteral("v.json"));
        QVERIFY(!l.config);
        QVERIFY2(l.error.contains(expected), qPrintable(l.error));
    }
};

QTEST_GUILESS_MAIN(TstVisionConfigFile)
#include "tst_visionconfigfile.moc"
