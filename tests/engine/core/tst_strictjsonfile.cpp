// The one file loader every strict config reader uses: bounded read with the
// path in every message, resources, and the format/version header.
#include "core/StrictJsonFile.h"

#include <QTemporaryDir>
#include <QtTest>

using namespace ssl;

namespace {
struct Load
{
    std::optional<int> value;
    QString error;
};

QString write(const QTemporaryDir &dir, const QString &name, const QByteArray &text)
{
    QFile f(dir.filePath(name));
    if (!f.open(QIODevice::WriteOnly) || f.write(text) != text.size())
        qFatal("cannot write %s", qPrintable(f.fileName()));
    return f.fileName();
}

QString headerError(const QByteArray &text, QJsonObject *rootOut = nullptr)
{
    StrictJson json(QStringLiteral("t.json"));
    QJsonObject root;
    const bool parsed = StrictJsonFile::header(json, text, root, QStringLiteral("ssl-station test"), 1,
                                               {QStringLiteral("format"), QStringLiteral("version"), QStringLiteral("x")});
    if (rootOut)
        *rootOut = root;
    return parsed ? json.error() : QStringLiteral("(not parsed) ") + json.error();
}
} // namespace

class TestStrictJsonFile : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void readsAWholeFileUpToTheLimit()
    {
        QTemporaryDir dir;
        const QString ten = write(dir, QStringLiteral("ten.json"), "0123456789");
        QString error;
        QCOMPARE(StrictJsonFile::read(ten, error, 10).value_or("?"), QByteArray("0123456789"));
        QVERIFY(error.isEmpty());
        QVERIFY(!StrictJsonFile::read(ten, error, 9));
        QCOMPARE(error, ten + QStringLiteral(": too large (more than 9 bytes)"));
    }

    void aMissingFileIsNamed()
    {
        QString error;
        QVERIFY(!StrictJsonFile::read(QStringLiteral("/nonexistent/x.json"), error));
        QVERIFY2(error.startsWith(QStringLiteral("/nonexistent/x.json: cannot open (")), qPrintable(error));
    }

    void builtInResourcesAreReadable()
    {
        QString error;
        const auto text = StrictJsonFile::read(QStringLiteral(":/scenarios/thesis-testbed.json"), error);
        QVERIFY2(text, qPrintable(error));
        QVERIFY(text->contains("\"ssl-station scenario\""));
    }

    void loadHandsTheTextAndPathToParse()
    {
        QTemporaryDir dir;
        const QString path = write(dir, QStringLiteral("n.txt"), "42");
        const auto parse = [](const QByteArray &text, const QString &source) { return Load{text.toInt(), source}; };
        const Load ok = StrictJsonFile::load<Load>(path, parse);
        QCOMPARE(ok.value.value_or(-1), 42);
        QCOMPARE(ok.error, path);
        const Load missing = StrictJsonFile::load<Load>(dir.filePath(QStringLiteral("none.txt")), parse);
        QVERIFY(!missing.value);
        QVERIFY(missing.error.contains(QStringLiteral("none.txt: cannot open")));
    }

    void writesAtomicallyAndNamesTheFileOnFailure()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("out.json"));
        QCOMPARE(StrictJsonFile::write(path, "{}\n"), QString());
        QString error;
        QCOMPARE(StrictJsonFile::read(path, error).value_or("?"), QByteArray("{}\n"));
        const QString bad = StrictJsonFile::write(QStringLiteral("/nonexistent/dir/out.json"), "{}");
        QVERIFY2(bad.startsWith(QStringLiteral("/nonexistent/dir/out.json: cannot write (")), qPrintable(bad));
    }

    void headerChecksFormatVersionAndKeys()
    {
        QJsonObject root;
        QCOMPARE(headerError(R"({"format": "ssl-station test", "version": 1, "x": 3})", &root), QString());
        QCOMPARE(root.value(QStringLiteral("x")).toInt(), 3);
        QCOMPARE(headerError(R"({"format": "other", "version": 1})"),
                 QStringLiteral("t.json: format: must be \"ssl-station test\""));
        QCOMPARE(headerError(R"({"format": "ssl-station test", "version": 2})"),
                 QStringLiteral("t.json: version: 2 is not supported (this build reads 1)"));
        const QString zero = headerError(R"({"format": "ssl-station test", "version": 0})");
        QVERIFY2(zero.startsWith(QStringLiteral("t.json: version: 0 is out of range")), qPrintable(zero));
        const QString unknown = headerError(R"({"format": "ssl-station test", "version": 1, "y": 1})");
        QVERIFY2(unknown.startsWith(QStringLiteral("t.json: y: unknown key")), qPrintable(unknown));
        QCOMPARE(headerError(R"({"version": 1})"), QStringLiteral("t.json: format: missing"));
        const QString array = headerError("[1, 2]");
        QVERIFY2(array.startsWith(QStringLiteral("(not parsed) t.json: the top level must be a JSON object")),
                 qPrintable(array));
        const QString broken = headerError("{\n\"format\": }");
        QVERIFY2(broken.startsWith(QStringLiteral("(not parsed) t.json: invalid JSON at line 2")), qPrintable(broken));
    }
};

QTEST_GUILESS_MAIN(TestStrictJsonFile)
#include "tst_strictjsonfile.moc"
