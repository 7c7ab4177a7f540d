#include "net/NetConfigFile.h"

#include <QtTest>

using namespace ssl;
using namespace ssl::net;

class TestNetConfigFile : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void readsEverySection()
    {
        const auto r = NetConfigFile::parse(R"({ "format": "ssl-station network", "version": 1,
            "vision":  { "address": "224.5.23.2:10006@eth1", "max_datagram_bytes": 9000 },
            "referee": { "address": "127.0.0.1:10003" },
            "grsim":   { "address": "127.0.0.1:20011", "team": "yellow" },
            "radio":   { "port": "/dev/ttyUSB0", "baud": 230400, "telemetry_period_s": 0.02 },
            "publish": { "address": "224.5.23.2:10006", "ttl": 2 } })",
                                            "net.json");
        QVERIFY2(r.config, qPrintable(r.error));
        const NetConfig &c = *r.config;
        QCOMPARE(c.vision->endpoint.interfaceName, QStringLiteral("eth1"));
        QCOMPARE(c.vision->maxDatagramBytes, 9000);
        QCOMPARE(c.referee->endpoint.port, quint16(10003));
        QCOMPARE(*c.grsim->team, Team::Yellow);
        QCOMPARE(c.radio->portName, QStringLiteral("/dev/ttyUSB0"));
        QCOMPARE(c.radio->baud, 230400);
        QCOMPARE(c.radio->telemetryPeriod_s, 0.02);
        QCOMPARE(c.publish->multicastTtl, 2);
        const auto minimal = NetConfigFile::parse(R"({"format": "ssl-station network", "version": 1,
            "grsim": {"address": "127.0.0.1:20011", "team": "both"}})", "m.json");
        QVERIFY(minimal.config);
        QVERIFY(!minimal.config->vision);
        QVERIFY(!minimal.config->grsim->team);
    }

    void errorsNameThePath()
    {
        auto error = [](const char *json) { return NetConfigFile::parse(json, "net.json").error; };
        QVERIFY(error(R"({"format": "ssl-station network", "version": 1, "vision": {"address": "nowhere"}})")
                    .contains(QStringLiteral("vision.address")));
        QVERIFY(error(R"({"format": "ssl-station network", "version": 1, "radio": {"port": "/dev/x", "baud": 5}})")
                    .contains(QStringLiteral("radio.baud")));
        QVERIFY(error(R"({"format": "ssl-station network", "version": 1, "grsim": {"address": ":1", "team": "red"}})")
                    .contains(QStringLiteral("grsim.team")));
        QVERIFY(error(R"({"format": "ssl-station network", "version": 1, "referee": {"address": ":1", "x": 1}})")
                    .contains(QStringLiteral("referee.x")));
        QVERIFY(error(R"({"format": "other", "version": 1})").contains(QStringLiteral("format")));
        QVERIFY(error("{").contains(QStringLiteral("net.json")));
        QVERIFY(NetConfigFile::load(QStringLiteral("/nonexistent/net.json")).error.contains(QStringLiteral("cannot open")));
    }
};

QTEST_APPLESS_MAIN(TestNetConfigFile)
#include "tst_netconfigfile.moc"
