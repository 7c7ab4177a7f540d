#include "CalibrateCommand.h"

#include "vision/CalibrationFile.h"
#include "vision/ChessboardCalibrator.h"

#include <QCommandLineParser>
#include <QDir>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

namespace ssl::app {

using vision::ChessboardCalibrator;

int CalibrateCommand::run(const QStringList &args, QTextStream &out, QTextStream &err)
{
    QCommandLineParser p;
    p.setApplicationDescription(QStringLiteral(
        "Calibrate a camera's lens from photos of a printed chessboard (intrinsics + distortion k1 k2 p1 p2,\n"
        "k3 with --fit-k3): finds the inner corners in every image, fits cv::calibrateCamera, prints the RMS\n"
        "and per-image reprojection errors and writes the camera's calibration file. The file has no\n"
        "extrinsics yet: click four or more field points in the tuning panel's calibration mode to add them."));
    p.addHelpOption();
    p.addOptions({
        {"images", "A folder of images, or a wildcard pattern (\"shots/cam0_*.png\"; quote it).", "DIR|PATTERN"},
        {"board", "Inner corners of the board, columns x rows (a board of 10 x 7 squares is 9x6).", "COLSxROWS"},
        {"square-mm", "Side of one square, millimetres.", "S"},
        {"camera-id", "Camera id written to the file (default 0).", "N", "0"},
        {"output", "Calibration file to write (default calib_cam<N>.json in the current folder).", "FILE"},
        {"fit-k3", "Also fit the 6th-order radial term k3 (wide-angle lenses); otherwise k3 = 0."},
        {"json", "Print one JSON object instead of text."},
    });
    const QString me = QStringLiteral("ssl-station calibrate: ");
    if (!p.parse(args)) {
        err << me << p.errorText() << "\n";
        return 2;
    }
    if (p.isSet("help")) {
        out << p.helpText();
        return 0;
    }
    auto usage = [&](const QString &message) {
        err << me << message << "\n";
        return 2;
    };
    auto failure = [&](const QString &message) {
        err << me << message << "\n";
        return 1;
    };
    if (!p.isSet("images"))
        return usage(QStringLiteral("--images is required (a folder or a wildcard pattern of chessboard photos)"));
    if (!p.isSet("board"))
        return usage(QStringLiteral("--board is required (inner corners, e.g. 9x6)"));
    if (!p.isSet("square-mm"))
        return usage(QStringLiteral("--square-mm is required (side of one square in millimetres)"));
    ChessboardCalibrator::Options options;
    QString error;
    if (!ChessboardCalibrator::parseBoard(p.value("board"), options.board, &error))
        return usage(QStringLiteral("--board: %1").arg(error));
    bool ok = false;
    const double square_mm = p.value("square-mm").toDouble(&ok);
    if (!ok || !(square_mm > 0.0) || square_mm > 10'000.0)
        return usage(QStringLiteral("--square-mm must be a positive number of millimetres (got \"%1\")").arg(p.value("square-mm")));
    options.square_m = square_mm / 1000.0;
    options.fitK3 = p.isSet("fit-k3");
    const int cameraId = p.value("camera-id").toInt(&ok);
    if (!ok || cameraId < 0 || cameraId > 255)
        return usage(QStringLiteral("--camera-id must be an integer 0–255"));
    const QString output = p.isSet("output") ? p.value("output") : QStringLiteral("calib_cam%1.json").arg(cameraId);
    const bool json = p.isSet("json");

    const QStringList files = ChessboardCalibrator::listImages(p.value("images"), &error);
    if (files.isEmpty())
        return failure(error);
    QElapsedTimer timer;
    timer.start();
    const ChessboardCalibrator::Result r = ChessboardCalibrator::calibrate(files, options);
    const double elapsed_s = double(timer.nsecsElapsed()) * 1e-9;
    if (!r.ok) {
        if (!r.notFound().isEmpty())
            err << me << "no board in: " << r.notFound().join(QStringLiteral(", ")) << "\n";
        if (!r.unreadable().isEmpty())
            err << me << "not readable as images: " << r.unreadable().join(QStringLiteral(", ")) << "\n";
        return failure(r.error);
    }
    const vision::CameraCalibration calibration = ChessboardCalibrator::toCalibration(r, cameraId);
    const QString saveError = vision::CalibrationFile::save(calibration, output);
    if (!saveError.isEmpty())
        return failure(saveError);

    const vision::CameraCalibration::Intrinsics &k = r.intrinsics;
    if (json) {
        QJsonArray images;
        for (const auto &i : r.images) {
            QJsonObject o{{"file", i.file}, {"found", i.found}};
            if (!i.readable)
                o.insert(QStringLiteral("readable"), false);
            if (i.error_px >= 0.0)
                o.insert(QStringLiteral("error_px"), i.error_px);
            images.append(o);
        }
        const QJsonObject root{
            {"camera_id", cameraId},
            {"board", QJsonObject{{"cols", options.board.width}, {"rows", options.board.height}, {"square_mm", square_mm}}},
            {"image", QJsonObject{{"width_px", k.width_px}, {"height_px", k.height_px}}},
            {"images_total", int(r.images.size())},
            {"views", r.views},
            {"rms_px", r.rms_px},
            {"intrinsics", QJsonObject{{"fx_px", k.fx}, {"fy_px", k.fy}, {"cx_px", k.cx}, {"cy_px", k.cy}}},
            {"distortion", QJsonObject{{"k1", k.k1}, {"k2", k.k2}, {"p1", k.p1}, {"p2", k.p2}, {"k3", k.k3}}},
            {"images", images},
            {"not_found", QJsonArray::fromStringList(r.notFound())},
            {"unreadable", QJsonArray::fromStringList(r.unreadable())},
            {"output", output},
            {"extrinsics", QStringLiteral("unset")},
            {"elapsed_s", elapsed_s},
        };
        out << QJsonDocument(root).toJson(QJsonDocument::Compact) << "\n";
        return 0;
    }
    out << QStringLiteral("Camera %1: %2 × %3 px, board %4 × %5 inner corners, %6 mm squares\n")
               .arg(cameraId)
               .arg(k.width_px)
               .arg(k.height_px)
               .arg(options.board.width)
               .arg(options.board.height)
               .arg(square_mm);
    out << QStringLiteral("Board found in %1 of %2 images (%3 s)\n").arg(r.views).arg(r.images.size()).arg(elapsed_s, 0, 'f', 2);
    out << QStringLiteral("RMS reprojection error: %1 px\n").arg(r.rms_px, 0, 'f', 4);
    out << "Per image:\n";
    for (const auto &i : r.images) {
        const QString name = QFileInfo(i.file).fileName();
        if (i.error_px >= 0.0)
            out << QStringLiteral("  %1  %2 px\n").arg(name, -32).arg(i.error_px, 0, 'f', 4);
        else
            out << QStringLiteral("  %1  %2\n").arg(name, -32).arg(i.readable ? QStringLiteral("board not found")
                                                                               : QStringLiteral("not an image"));
    }
    out << QStringLiteral("Intrinsics: fx %1 px, fy %2 px, cx %3 px, cy %4 px\n")
               .arg(k.fx, 0, 'f', 3)
               .arg(k.fy, 0, 'f', 3)
               .arg(k.cx, 0, 'f', 3)
               .arg(k.cy, 0, 'f', 3);
    out << QStringLiteral("Distortion: k1 %1, k2 %2, p1 %3, p2 %4, k3 %5%6\n")
               .arg(k.k1, 0, 'g', 6)
               .arg(k.k2, 0, 'g', 6)
               .arg(k.p1, 0, 'g', 6)
               .arg(k.p2, 0, 'g', 6)
               .arg(k.k3, 0, 'g', 6)
               .arg(options.fitK3 ? QString() : QStringLiteral(" (fixed)"));
    const QStringList missing = r.notFound();
    if (!missing.isEmpty())
        out << "Board not found in: " << missing.join(QStringLiteral(", ")) << "\n";
    if (!r.unreadable().isEmpty())
        out << "Not readable as images: " << r.unreadable().join(QStringLiteral(", ")) << "\n";
    out << "Wrote " << QDir::toNativeSeparators(output)
        << " (extrinsics unset: click four or more field points in the tuning panel's calibration mode)\n";
    return 0;
}

} // namespace ssl::app
