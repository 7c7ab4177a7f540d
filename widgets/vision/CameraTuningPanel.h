#pragma once

#include "core/FieldGeometry.h"
#include "core/RobotPattern.h"
#include "vision/AutoCalibrationReport.h"
#include "vision/CameraCalibration.h"
#include "vision/ColorThresholds.h"
#include "vision/VisionSnapshot.h"

#include <QMetaType>
#include <QWidget>

#include <array>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLineEdit;
class QLabel;
class QListWidget;
class QPushButton;
class QSlider;
class QSpinBox;

namespace ssl::vision {
class AutoColorCalibrator;
}

namespace ssl::widgets {

class CameraImageView;

// Camera and colour-threshold tuning (thesis 4.2.1; ssl-vision's way of
// sampling colours by clicking the image). Shows the frames handed to
// showSnapshot() — it never owns the engine — with overlays or one class's
// mask (thesis Fig. 4.4), edits each class's Y/Cr/Cb low/high with sliders
// and spin boxes, widens a class by clicking or dragging a box on the image
// (shift: exclude), has undo, save, load and revert, and a calibration mode
// (the field model over the image, click field points, fit, reprojection
// error). Every change is emitted as a whole value (thresholdsChanged,
// calibrationChanged) for the engine to apply from its next frame.
class CameraTuningPanel : public QWidget
{
    Q_OBJECT
public:
    explicit CameraTuningPanel(QWidget *parent = nullptr);
    ~CameraTuningPanel() override;

    const vision::ColorThresholds &thresholds() const { return m_thresholds; }
    const vision::CameraCalibration &calibration() const { return m_calibration; }
    int selectedClass() const;
    void selectClass(int index);
    void setField(const FieldGeometry &field) { m_field = field; updateFieldModel(); }

    // The mask view: pixels of the selected class in the last frame, under
    // the panel's current thresholds (CV_8U 0/255; empty without a frame).
    const cv::Mat &mask() const { return m_mask; }
    void setMaskView(bool on);

    // Sampling, in camera pixels: widen (or, with exclude, shrink) the
    // selected class by the colours of the box.
    void sample(const QRect &imageBox, bool exclude);
    bool undo();
    bool loadThresholds(const QString &path);
    bool saveThresholds(const QString &path);
    void revert(); // back to the last loaded/saved thresholds
    // The file the thresholds were last loaded from or saved to (empty: the default resource).
    QString thresholdsPath() const { return m_path; }
    QString statusText() const;
    // The camera's status line (fps, stage times, the online colour update when it is on).
    QString cameraText() const;

    // Calibration mode: clicks assign the selected field point's pixel.
    void setCalibrationMode(bool on);
    void addCalibrationPoint(const Eigen::Vector3d &field, const QPointF &pixel);
    // solvePnP over the clicked points; false (reason in the status) when it cannot.
    bool fitCalibration();
    double reprojectionError_px() const { return m_reprojection_px; }

    // Lens from chessboard photos (vision::ChessboardCalibrator, the code of
    // `ssl-station calibrate`) in a folder or wildcard pattern, with the board
    // and square size of the panel's fields. Replaces the intrinsics; the
    // pose is refitted from the clicked field points when there are ≥ 4,
    // otherwise it is dropped (click the points, then Fit). Emits
    // calibrationChanged unless that would replace a complete calibration by
    // one without a pose. false (reason in the label) when it cannot; the
    // old calibration stays.
    bool calibrateLens(const QString &folderOrPattern);
    void setChessboard(const QString &board, double square_mm);
    double lensRms_px() const { return m_lensRms_px; }
    QString lensText() const;
    // The "Lens from chessboard images…" button asks this for the folder
    // (default: a QFileDialog); tests replace it.
    void setFolderPicker(std::function<QString()> picker) { m_folderPicker = std::move(picker); }

    // Automatic colour calibration (issue 17; vision::AutoColorCalibrator, the
    // code of `ssl-station vision-calibrate`): the next `frames` snapshots
    // (full size; a down-scaled one is scaled back to the calibration's size)
    // are collected, then the result is shown as a preview — every class's
    // mask in its display colour over the last frame, and the report in the
    // status — until applyAutoCalibration() makes it the thresholds (one undo
    // step) or discardAutoCalibration() drops it. Needs a calibration with a
    // pose; false (reason in the status) without one.
    static constexpr int kAutoCalibrationFrames = 20;
    bool startAutoCalibration(PatternScheme scheme = PatternScheme::SslStandard, int frames = kAutoCalibrationFrames);
    bool autoCalibrating() const { return m_autoFramesLeft > 0; }
    const std::optional<vision::AutoCalibrationReport> &autoCalibrationReport() const { return m_autoReport; }
    // The preview: CV_8U class index + 1 per pixel of the last frame under the
    // proposed thresholds (empty without a proposal).
    const cv::Mat &previewLabels() const { return m_previewLabels; }
    bool applyAutoCalibration();
    void discardAutoCalibration();
    // One-click seed during the preview (when a class is missing or warned):
    // the ball or a robot is at `imagePixel` (full-size camera pixels) of the
    // previewed frame; the calibration is redone with it and the preview
    // refreshed. false (reason in the auto-calibration label) without a
    // preview or without a blob of that object's size there. In the view:
    // pick "click seeds: ball/robot" and click the object.
    enum class Seed { None, Ball, Robot };
    bool seedAutoCalibration(Seed role, const QPointF &imagePixel);
    void setSeedMode(Seed role);
    QString autoCalibrationText() const;

    CameraImageView *view() const { return m_view; }
    QCheckBox *onlineUpdateBox() const { return m_onlineBox; }
    QCheckBox *autoExposureBox() const { return m_exposureBox; }
    QSlider *slider(int channel, bool high) const { return m_sliders[std::size_t(2 * channel + (high ? 1 : 0))]; }

public Q_SLOTS:
    void showSnapshot(const ssl::vision::VisionSnapshot &snapshot);
    void setThresholds(const ssl::vision::ColorThresholds &thresholds);
    void setCalibration(const ssl::vision::CameraCalibration &calibration);

Q_SIGNALS:
    void thresholdsChanged(const ssl::vision::ColorThresholds &thresholds);
    void calibrationChanged(int cameraId, const ssl::vision::CameraCalibration &calibration);
    // The "follow daylight" box: VisionConfig::onlineColorUpdate of the running pipelines.
    void onlineColorUpdateChanged(bool on);
    // The "auto exposure" box: VisionConfig::autoExposure of the running pipelines.
    void autoExposureChanged(bool on);

private:
    void buildUi();
    void applyEdit(const vision::ColorThresholds &next); // push undo, emit, refresh
    void refreshClassControls();
    void refreshMask();
    void updateFieldModel();
    void onSampled(const QRect &box, Qt::KeyboardModifiers modifiers);
    std::vector<std::pair<QString, Eigen::Vector3d>> fieldPoints() const;
    void feedAutoCalibration();
    void refreshPreview();
    void showAutoReport();
    void showMask();

    vision::ColorThresholds m_thresholds, m_saved;
    std::vector<vision::ColorThresholds> m_undo;
    vision::CameraCalibration m_calibration;
    vision::VisionSnapshot m_snapshot;
    FieldGeometry m_field = FieldGeometry::divisionB();
    cv::Mat m_mask;
    QString m_path, m_status;
    bool m_updating = false;
    bool m_calibrating = false;
    std::vector<Eigen::Vector3d> m_calibField;
    std::vector<Eigen::Vector2d> m_calibPixels;
    double m_reprojection_px = -1.0;
    double m_lensRms_px = -1.0;
    std::function<QString()> m_folderPicker;
    QLineEdit *m_boardEdit = nullptr;
    QDoubleSpinBox *m_squareSpin = nullptr;

    CameraImageView *m_view = nullptr;
    QListWidget *m_classes = nullptr;
    std::array<QSlider *, 6> m_sliders{};
    std::array<QSpinBox *, 6> m_spins{};
    QCheckBox *m_maskBox = nullptr, *m_overlayBox = nullptr, *m_calibBox = nullptr;
    QComboBox *m_fieldPoint = nullptr;
    QLabel *m_statusLabel = nullptr, *m_cameraLabel = nullptr, *m_calibLabel = nullptr;
    QPushButton *m_undoButton = nullptr;
    std::unique_ptr<vision::AutoColorCalibrator> m_autoCalibrator;
    int m_autoFramesLeft = 0;
    std::optional<vision::AutoCalibrationReport> m_autoReport;
    cv::Mat m_previewLabels, m_previewImage, m_previewView;
    QComboBox *m_autoPattern = nullptr, *m_seedMode = nullptr;
    QPushButton *m_autoButton = nullptr, *m_applyAuto = nullptr, *m_discardAuto = nullptr;
    QLabel *m_autoLabel = nullptr;
    QCheckBox *m_onlineBox = nullptr;
    bool m_onlineTouched = false;
    QCheckBox *m_exposureBox = nullptr;
    bool m_exposureTouched = false;
};

} // namespace ssl::widgets

Q_DECLARE_METATYPE(ssl::vision::ColorThresholds)
Q_DECLARE_METATYPE(ssl::vision::CameraCalibration)
Q_DECLARE_METATYPE(ssl::vision::VisionSnapshot)
