#include "widgets/vision/CameraImageView.h"

#include "core/RobotSpec.h"
#include <opencv2/imgproc.hpp>

#include <QMouseEvent>
#include <QPainter>

#include <cmath>

namespace ssl::widgets {

namespace {
constexpr double kArrowLength_px = 14.0;
constexpr double kArrowAhead_m = 0.12;
constexpr double kRobotRadius_m = RobotSpec::kSslRadius_m;
constexpr int kDragThreshold_px = 3;

QColor classColor(const vision::ColorClass &c)
{
    return QColor(c.displayRgb[0], c.displayRgb[1], c.displayRgb[2]);
}
// Small enough that the panel (this view beside its controls column) fits
// the camera dock on a 1366 × 768 screen; the image keeps its aspect ratio
// inside whatever it gets.
constexpr int kMinWidth_px = 240, kMinHeight_px = 180;
} // namespace

CameraImageView::CameraImageView(QWidget *parent) : QWidget(parent)
{
    setMinimumSize(kMinWidth_px, kMinHeight_px);
    setMouseTracking(false);
    setCursor(Qt::CrossCursor);
}

void CameraImageView::setSnapshot(const vision::VisionSnapshot &snapshot, const vision::ColorThresholds &thresholds)
{
    m_snapshot = snapshot;
    m_thresholds = thresholds;
    m_scale = snapshot.scale > 0.0 ? snapshot.scale : 1.0;
    if (snapshot.image.type() == CV_8UC3) {
        cv::Mat rgb;
        cv::cvtColor(snapshot.image, rgb, cv::COLOR_BGR2RGB);
        m_image = QImage(rgb.data, rgb.cols, rgb.rows, static_cast<int>(rgb.step), QImage::Format_RGB888).copy();
    } else {
        m_image = QImage();
    }
    update();
}

void CameraImageView::setMask(const cv::Mat &mask)
{
    if (mask.type() == CV_8UC3 && !mask.empty()) { // a coloured view (BGR), e.g. the auto-calibration's preview
        cv::Mat rgb;
        cv::cvtColor(mask, rgb, cv::COLOR_BGR2RGB);
        m_mask = QImage(rgb.data, rgb.cols, rgb.rows, static_cast<int>(rgb.step), QImage::Format_RGB888).copy();
    } else if (mask.empty() || mask.type() != CV_8U) {
        m_mask = QImage();
    } else {
        m_mask = QImage(mask.data, mask.cols, mask.rows, static_cast<int>(mask.step), QImage::Format_Grayscale8).copy();
    }
    update();
}

QRectF CameraImageView::imageRect() const
{
    const QSizeF img = m_image.isNull() ? QSizeF(4, 3) : QSizeF(m_image.size());
    const double s = std::min(width() / img.width(), height() / img.height());
    const QSizeF shown = img * s;
    return {QPointF((width() - shown.width()) / 2.0, (height() - shown.height()) / 2.0), shown};
}

QPointF CameraImageView::toImage(const QPointF &p) const
{
    const QRectF r = imageRect();
    if (m_image.isNull() || r.width() <= 0.0)
        return {};
    const double k = m_image.width() / r.width(); // image pixels per widget pixel
    // Pixel centres at integers (OpenCV): widget x = r.left + (u + 0.5)/k.
    return {((p.x() - r.left()) * k - 0.5) / m_scale, ((p.y() - r.top()) * k - 0.5) / m_scale};
}

QPointF CameraImageView::toWidget(const QPointF &q) const
{
    const QRectF r = imageRect();
    if (m_image.isNull())
        return {};
    const double k = r.width() / m_image.width();
    return {r.left() + (q.x() * m_scale + 0.5) * k, r.top() + (q.y() * m_scale + 0.5) * k};
}

void CameraImageView::paintEvent(QPaintEvent *)
{
    QPainter p(this);
    p.fillRect(rect(), QColor(30, 30, 30));
    if (m_image.isNull()) {
        p.setPen(Qt::lightGray);
        p.drawText(rect(), Qt::AlignCenter, tr("no frame yet"));
        return;
    }
    const QRectF r = imageRect();
    p.drawImage(r, m_mask.isNull() ? m_image : m_mask);
    p.setRenderHint(QPainter::Antialiasing);
    p.setClipRect(r);
    // Field model of the calibration.
    if (!m_fieldModel.empty()) {
        p.setPen(QPen(QColor(0, 255, 255, 200), 1.0, Qt::DashLine));
        for (const auto &line : m_fieldModel) {
            QPolygonF poly;
            for (const QPointF &q : line)
                poly << toWidget(q);
            p.drawPolyline(poly);
        }
    }
    p.setPen(QPen(QColor(255, 60, 60), 2.0));
    for (const QPointF &q : m_clicked) {
        const QPointF w = toWidget(q);
        p.drawLine(w + QPointF(-6, 0), w + QPointF(6, 0));
        p.drawLine(w + QPointF(0, -6), w + QPointF(0, 6));
    }
    if (m_overlays) {
        const double k = r.width() / m_image.width() * m_scale; // widget px per camera px
        for (const vision::Blob &b : m_snapshot.result.blobs) {
            if (b.classIndex < 0 || b.classIndex >= int(m_thresholds.classes.size()))
                continue;
            p.setPen(QPen(classColor(m_thresholds.classes[std::size_t(b.classIndex)]), 1.0));
            p.setBrush(Qt::NoBrush);
            const QPointF tl = toWidget({b.left - 0.5, b.top - 0.5});
            p.drawRect(QRectF(tl, QSizeF((b.right - b.left + 1) * k, (b.bottom - b.top + 1) * k)));
        }
        QFont f = font();
        f.setBold(true);
        p.setFont(f);
        for (const RobotDetection &d : m_snapshot.result.detections.robots) {
            const QPointF c = toWidget({d.pixel.x(), d.pixel.y()});
            const QColor col = d.robot.team == Team::Blue ? QColor(80, 140, 255) : QColor(255, 230, 0);
            p.setPen(QPen(col, 2.0));
            // Arrow to the point 0.12 m ahead and the 0.09 m outline, through the calibration.
            const Eigen::Vector2d ahead = d.position_m + kArrowAhead_m * Eigen::Vector2d(std::cos(d.orientation_rad),
                                                                                     std::sin(d.orientation_rad));
            const auto tip = m_calib.fieldToPixel({ahead.x(), ahead.y(), d.height_m});
            const auto side = m_calib.fieldToPixel({d.position_m.x() + kRobotRadius_m, d.position_m.y(), d.height_m});
            const auto centre = m_calib.fieldToPixel({d.position_m.x(), d.position_m.y(), d.height_m});
            if (tip && side && centre) {
                const QPointF d0 = toWidget({side->x(), side->y()}) - toWidget({centre->x(), centre->y()});
                const double radius = std::hypot(d0.x(), d0.y());
                p.drawEllipse(c, radius, radius);
                p.drawLine(c, toWidget({tip->x(), tip->y()}));
            } else {
                p.drawEllipse(c, kArrowLength_px, kArrowLength_px);
            }
            p.setPen(Qt::white);
            p.drawText(c + QPointF(8, -8), QString::number(d.robot.id));
        }
        p.setPen(QPen(QColor(255, 128, 0), 2.0));
        for (const BallDetection &b : m_snapshot.result.detections.balls) {
            const QPointF c = toWidget({b.pixel.x(), b.pixel.y()});
            p.drawEllipse(c, 7.0, 7.0);
        }
    }
    if (m_dragStart) {
        p.setPen(QPen(Qt::white, 1.0, Qt::DashLine));
        p.setBrush(Qt::NoBrush);
        p.drawRect(QRectF(*m_dragStart, m_dragNow).normalized());
    }
}

void CameraImageView::mousePressEvent(QMouseEvent *event)
{
    if (event->button() != Qt::LeftButton)
        return;
    m_dragStart = event->pos();
    m_dragNow = event->pos();
}

void CameraImageView::mouseMoveEvent(QMouseEvent *event)
{
    if (!m_dragStart)
        return;
    m_dragNow = event->pos();
    update();
}

void CameraImageView::mouseReleaseEvent(QMouseEvent *event)
{
    if (!m_dragStart || event->button() != Qt::LeftButton)
        return;
    const QPointF a = toImage(*m_dragStart), b = toImage(event->pos());
    const bool box = (event->pos() - m_dragStart->toPoint()).manhattanLength() > kDragThreshold_px;
    m_dragStart.reset();
    update();
    if (m_image.isNull())
        return;
    const QPoint pa(int(std::lround(a.x())), int(std::lround(a.y())));
    const QPoint pb(int(std::lround(b.x())), int(std::lround(b.y())));
    Q_EMIT sampled(box ? QRect(pa, pb).normalized() : QRect(pb, QSize(1, 1)), event->modifiers());
}

} // namespace ssl::widgets
