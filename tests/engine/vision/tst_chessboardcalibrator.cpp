// ChessboardCalibrator's plumbing: board parsing, image listing (folder,
// wildcard, numeric order), unreadable files and mixed image sizes, and the
// per-view errors against corners projected independently.
#include "vision/ChessboardCalibrator.h"

#include "../../common/SyntheticChessboard.h"

#include <opencv2/imgcodecs.hpp>

#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <QtTest>

using ssl::testing::SyntheticChessboard;
using ssl::vision::ChessboardCalibrator;

class TstChessboardCalibrator : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void parseBoard()
    {
        cv::Size s;
        QVERIFY(ChessboardCalibrator::parseBoard("9x6", s) && s == cv::Size(9, 6));
        QVERIFY(ChessboardCalibrator::parseBoard(" 7 X 5 ", s) && s == cv::Size(7, 5));
        QVERIFY(ChessboardCalibrator::parseBoard(QString::fromUtf8("8\u00D75"), s) && s == cv::Size(8, 5));
        QString error;
        for (const char *bad : {"", "9", "9x", "x6", "1x6", "9x1", "-9x6", "9x6x2", "nine by six"}) {
            QVERIFY2(!ChessboardCalibrator::parseBoard(QLatin1String(bad), s, &error), bad);
            QVERIFY(error.contains("COLSxROWS"));
        }
    }

    void listImages()
    {
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        const cv::Mat grey(8, 8, CV_8U, cv::Scalar(50));
        for (const char *n : {"a_10.png", "a_2.png", "a_1.jpg", "b.bmp"})
            QVERIFY(cv::imwrite(QDir(dir.path()).filePath(QLatin1String(n)).toStdString(), grey));
        QFile text(QDir(dir.path()).filePath("notes.txt"));
        QVERIFY(text.open(QIODevice::WriteOnly));
        text.write("not an image");
        text.close();
        auto names = [](const QStringList &files) {
            QStringList out;
            for (const QString &f : files)
                out << QFileInfo(f).fileName();
            return out;
        };
        QCOMPARE(names(ChessboardCalibrator::listImages(dir.path())),
                 QStringList({"a_1.jpg", "a_2.png", "a_10.png", "b.bmp"})); // numeric order, images only
        QCOMPARE(names(ChessboardCalibrator::listImages(QDir(dir.path()).filePath("a_*.png"))),
                 QStringList({"a_2.png", "a_10.png"}));
        QString error;
        QVERIFY(ChessboardCalibrator::listImages(QDir(dir.path()).filePath("c_*.png"), &error).isEmpty());
        QVERIFY(error.contains("no images"));
        QVERIFY(ChessboardCalibrator::listImages(QDir(dir.path()).filePath("nope"), &error).isEmpty());
        QVERIFY(error.contains("no such folder"));
    }

    void perViewErrorsAndBadFiles()
    {
        const cv::Size image(480, 360), board(7, 5);
        const cv::Matx33d K(450.0, 0.0, 240.0, 0.0, 450.0, 180.0, 0.0, 0.0, 1.0);
        const cv::Vec<double, 5> D(-0.05, 0.0, 0.0, 0.0, 0.0);
        const SyntheticChessboard camera(image, K, D, board, 0.025);
        std::vector<cv::Mat> images;
        QStringList names;
        const double tilts[][3] = {{0, 0, 0}, {25, 0, 5}, {0, 25, -5}, {-20, -20, 10}};
        int i = 0;
        for (const auto &t : tilts) {
            cv::Vec3d r, tv;
            const cv::Vec3d centre(0.04 * (i % 2 ? 1 : -1), 0.03 * (i % 3 ? 1 : -1), 0.4);
            SyntheticChessboard::pose(t[0], t[1], t[2], centre, board, 0.025, r, tv);
            images.push_back(camera.render(r, tv, unsigned(i) + 7));
            names << QStringLiteral("view%1").arg(i++);
        }
        images.emplace_back(); // a file imread could not decode
        names << QStringLiteral("broken");
        ChessboardCalibrator::Options o;
        o.board = board;
        o.square_m = 0.025;
        const ChessboardCalibrator::Result r = ChessboardCalibrator::calibrate(images, names, o);
        QVERIFY2(r.ok, qPrintable(r.error));
        QCOMPARE(r.views, 4);
        QCOMPARE(r.unreadable(), QStringList{"broken"});
        QVERIFY(r.notFound().isEmpty());
        // The RMS over all views is the root of the mean of the squared
        // per-view RMS errors (every view has the same 35 corners).
        double sum = 0.0;
        for (int v = 0; v < 4; ++v) {
            QVERIFY(r.images[std::size_t(v)].error_px > 0.0);
            sum += r.images[std::size_t(v)].error_px * r.images[std::size_t(v)].error_px;
        }
        QVERIFY(std::abs(std::sqrt(sum / 4.0) - r.rms_px) < 1e-6);
        QCOMPARE(r.images.back().error_px, -1.0);
        const auto c = ChessboardCalibrator::toCalibration(r, 5);
        QCOMPARE(c.cameraId(), 5);
        QVERIFY(c.hasIntrinsics() && !c.hasExtrinsics());

        // Mixed sizes: one camera at a time.
        images.back() = cv::Mat(100, 100, CV_8U, cv::Scalar(0));
        const ChessboardCalibrator::Result mixed = ChessboardCalibrator::calibrate(images, names, o);
        QVERIFY(!mixed.ok);
        QVERIFY2(mixed.error.contains("broken") && mixed.error.contains("480 × 360"), qPrintable(mixed.error));
        // Nothing, or nothing readable.
        QVERIFY(ChessboardCalibrator::calibrate(std::vector<cv::Mat>{}, {}, o).error.contains("no images"));
        QVERIFY(ChessboardCalibrator::calibrate(std::vector<cv::Mat>(2), {"x", "y"}, o).error.contains("could be read"));
    }
};

QTEST_GUILESS_MAIN(TstChessboardCalibrator)
#include "tst_chessboardcalibrator.moc"
