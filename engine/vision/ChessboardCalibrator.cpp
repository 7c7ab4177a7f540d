#include "vision/ChessboardCalibrator.h"

#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>

#include <QDir>
#include <QFileInfo>
#include <QRegularExpression>

#include <algorithm>
#include <cmath>

namespace ssl::vision {

namespace {
constexpr int kMinViews = 3;

const QStringList &imageFilters()
{
    static const QStringList f{"*.png", "*.jpg", "*.jpeg", "*.bmp", "*.tif", "*.tiff",
                               "*.PNG", "*.JPG", "*.JPEG", "*.BMP", "*.TIF", "*.TIFF"};
    return f;
}
// Natural order: runs of digits compare by value (QCollator's numeric mode
// needs ICU, which the C locale may lack).
bool naturalLess(const QString &a, const QString &b)
{
    int i = 0, j = 0;
    while (i < a.size() && j < b.size()) {
        if (a[i].isDigit() && b[j].isDigit()) {
            int ei = i, ej = j;
            while (ei < a.size() && a[ei].isDigit())
                ++ei;
            while (ej < b.size() && b[ej].isDigit())
                ++ej;
            const qulonglong va = a.mid(i, ei - i).toULongLong(), vb = b.mid(j, ej - j).toULongLong();
            if (va != vb)
                return va < vb;
            i = ei;
            j = ej;
        } else {
            if (a[i] != b[j])
                return a[i] < b[j];
            ++i;
            ++j;
        }
    }
    return a.size() - i < b.size() - j;
}
} // namespace

QStringList ChessboardCalibrator::Result::notFound() const
{
    QStringList out;
    for (const ImageResult &i : images)
        if (i.readable && !i.found)
            out << i.file;
    return out;
}

QStringList ChessboardCalibrator::Result::unreadable() const
{
    QStringList out;
    for (const ImageResult &i : images)
        if (!i.readable)
            out << i.file;
    return out;
}

bool ChessboardCalibrator::parseBoard(const QString &text, cv::Size &out, QString *error)
{
    static const QRegularExpression re(QStringLiteral("^\\s*(\\d+)\\s*[xX\u00D7]\\s*(\\d+)\\s*$"));
    const QRegularExpressionMatch m = re.match(text);
    const int cols = m.hasMatch() ? m.captured(1).toInt() : 0, rows = m.hasMatch() ? m.captured(2).toInt() : 0;
    if (!m.hasMatch() || cols < 2 || rows < 2) {
        if (error)
            *error = QStringLiteral("bad board \"%1\": expected COLSxROWS inner corners, each at least 2 (e.g. 9x6)")
                         .arg(text);
        return false;
    }
    out = cv::Size(cols, rows);
    return true;
}

QStringList ChessboardCalibrator::listImages(const QString &folderOrPattern, QString *error)
{
    QStringList files;
    const QFileInfo info(folderOrPattern);
    QDir dir;
    QStringList filters;
    if (info.isDir()) {
        dir = QDir(folderOrPattern);
        filters = imageFilters();
    } else if (folderOrPattern.contains(QRegularExpression(QStringLiteral("[*?\\[]")))) {
        dir = info.dir();
        filters << info.fileName();
    } else if (info.isFile()) {
        return {folderOrPattern};
    } else {
        if (error)
            *error = QStringLiteral("%1: no such folder or file").arg(folderOrPattern);
        return {};
    }
    for (const QString &name : dir.entryList(filters, QDir::Files))
        files << dir.filePath(name);
    std::sort(files.begin(), files.end(), naturalLess); // img_2 before img_10
    files.removeDuplicates();
    if (files.isEmpty() && error)
        *error = QStringLiteral("%1: no images (png, jpg, jpeg, bmp, tif, tiff)").arg(folderOrPattern);
    return files;
}

ChessboardCalibrator::Result ChessboardCalibrator::calibrate(const QStringList &files, const Options &options)
{
    std::vector<cv::Mat> images;
    images.reserve(std::size_t(files.size()));
    for (const QString &f : files)
        images.push_back(cv::imread(f.toStdString(), cv::IMREAD_GRAYSCALE));
    return calibrate(images, files, options);
}

ChessboardCalibrator::Result ChessboardCalibrator::calibrate(const std::vector<cv::Mat> &images,
                                                             const QStringList &names, const Options &options)
{
    Result r;
    auto fail = [&](const QString &message) {
        r.ok = false;
        r.error = message;
        return r;
    };
    if (images.empty())
        return fail(QStringLiteral("no images"));
    if (options.board.width < 2 || options.board.height < 2)
        return fail(QStringLiteral("bad board: need at least 2 × 2 inner corners"));
    if (!(options.square_m > 0.0))
        return fail(QStringLiteral("bad square size: must be > 0"));

    std::vector<std::size_t> used; // indices into r.images of the views given to calibrateCamera
    for (std::size_t i = 0; i < images.size(); ++i) {
        ImageResult ir;
        ir.file = i < std::size_t(names.size()) ? names[int(i)] : QStringLiteral("image %1").arg(i);
        const cv::Mat &img = images[i];
        ir.readable = !img.empty();
        if (ir.readable) {
            const cv::Size size(img.cols, img.rows);
            if (r.imageSize.area() == 0)
                r.imageSize = size;
            else if (size != r.imageSize)
                return fail(QStringLiteral("%1: %2 × %3 px, but the first image is %4 × %5 px (one camera at a time)")
                                .arg(ir.file)
                                .arg(size.width)
                                .arg(size.height)
                                .arg(r.imageSize.width)
                                .arg(r.imageSize.height));
            ir.found = CameraCalibration::findChessboard(img, options.board, ir.corners);
            if (ir.found)
                used.push_back(r.images.size());
        }
        r.images.push_back(std::move(ir));
    }
    r.views = int(used.size());
    if (r.imageSize.area() == 0)
        return fail(QStringLiteral("none of the %1 files could be read as an image").arg(images.size()));
    if (r.views < kMinViews)
        return fail(QStringLiteral("the %1 × %2 board was found in %3 of %4 images; calibration needs at least %5")
                        .arg(options.board.width)
                        .arg(options.board.height)
                        .arg(r.views)
                        .arg(images.size())
                        .arg(kMinViews));

    std::vector<cv::Point3f> board;
    for (int row = 0; row < options.board.height; ++row)
        for (int col = 0; col < options.board.width; ++col)
            board.emplace_back(float(col * options.square_m), float(row * options.square_m), 0.f);
    std::vector<std::vector<cv::Point3f>> objectPoints(used.size(), board);
    std::vector<std::vector<cv::Point2f>> imagePoints;
    for (std::size_t i : used)
        imagePoints.push_back(r.images[i].corners);
    cv::Mat K, D, stdIntr, stdExtr, perView;
    std::vector<cv::Mat> rvecs, tvecs;
    const int flags = options.fitK3 ? 0 : cv::CALIB_FIX_K3;
    try {
        r.rms_px = cv::calibrateCamera(objectPoints, imagePoints, r.imageSize, K, D, rvecs, tvecs, stdIntr, stdExtr,
                                       perView, flags,
                                       cv::TermCriteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 100, 1e-12));
    } catch (const cv::Exception &e) {
        return fail(QStringLiteral("cv::calibrateCamera failed: %1").arg(QString::fromStdString(e.msg)));
    }
    if (!std::isfinite(r.rms_px) || K.empty())
        return fail(QStringLiteral("cv::calibrateCamera did not converge"));
    for (std::size_t v = 0; v < used.size(); ++v)
        r.images[used[v]].error_px = perView.at<double>(int(v));
    CameraCalibration::Intrinsics &k = r.intrinsics;
    k.width_px = r.imageSize.width;
    k.height_px = r.imageSize.height;
    k.fx = K.at<double>(0, 0);
    k.fy = K.at<double>(1, 1);
    k.cx = K.at<double>(0, 2);
    k.cy = K.at<double>(1, 2);
    const double *d = D.ptr<double>(0);
    k.k1 = d[0];
    k.k2 = d[1];
    k.p1 = d[2];
    k.p2 = d[3];
    k.k3 = D.total() > 4 ? d[4] : 0.0;
    r.ok = true;
    return r;
}

CameraCalibration ChessboardCalibrator::toCalibration(const Result &result, int cameraId)
{
    return CameraCalibration(cameraId, result.intrinsics);
}

} // namespace ssl::vision
