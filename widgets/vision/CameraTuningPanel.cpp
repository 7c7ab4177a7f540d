#include "widgets/vision/CameraTuningPanel.h"

#include "widgets/vision/CameraImageView.h"
#include "vision/AutoColorCalibrator.h"
#include "vision/ChessboardCalibrator.h"
#include "vision/ColorLut.h"
#include "vision/ColorSegmenter.h"
#include "vision/ThresholdsFile.h"

#include <opencv2/imgproc.hpp>

#include <QCheckBox>
#include <QApplication>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPushButton>
#include <QScrollArea>
#include <QStyle>
#include <QSlider>
#include <QSpinBox>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace ssl::widgets {

using namespace ssl::vision;

namespace {
const char *const kChannelNames[3] = {"Y", "Cr", "Cb"};
constexpr int kFieldModelSamples = 24; // per line segment (distortion bends them)
constexpr std::size_t kMaxUndo = 100;
// The controls column, unless its widest row needs more: narrow enough that
// the panel fits the camera dock on a 1366 × 768 screen without scrolling
// sideways (buttons in pairs, short labels with tooltips, combo boxes that
// elide their items).
constexpr int kSideWidth_px = 280;
constexpr int kComboMinChars = 8; // a combo box shrinks to this many characters (its items elided)
constexpr int kBoardEditWidth_px = 60;

// A grid for buttons in pairs, both columns the same width.
QGridLayout *twoColumns()
{
    auto *g = new QGridLayout;
    g->setColumnStretch(0, 1);
    g->setColumnStretch(1, 1);
    return g;
}

void addPair(QGridLayout *grid, int row, QWidget *left, QWidget *right)
{
    grid->addWidget(left, row, 0);
    grid->addWidget(right, row, 1);
}

// The combo box no longer asks for its longest item's width.
void shrinkable(QComboBox *box)
{
    box->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    box->setMinimumContentsLength(kComboMinChars);
}
} // namespace

CameraTuningPanel::~CameraTuningPanel() = default;

CameraTuningPanel::CameraTuningPanel(QWidget *parent) : QWidget(parent)
{
    qRegisterMetaType<ColorThresholds>();
    qRegisterMetaType<CameraCalibration>();
    qRegisterMetaType<VisionSnapshot>();
    buildUi();
    const ThresholdsLoad load = ThresholdsFile::load(ThresholdsFile::defaultPath());
    if (load.thresholds) {
        m_thresholds = m_saved = *load.thresholds;
        m_path.clear();
    }
    refreshClassControls();
}

void CameraTuningPanel::buildUi()
{
    m_view = new CameraImageView(this);
    connect(m_view, &CameraImageView::sampled, this, &CameraTuningPanel::onSampled);

    m_classes = new QListWidget(this);
    m_classes->setMaximumHeight(150);
    connect(m_classes, &QListWidget::currentRowChanged, this, [this] {
        refreshClassControls();
        refreshMask();
    });

    auto *grid = new QGridLayout;
    for (int ch = 0; ch < 3; ++ch) {
        for (int hi = 0; hi < 2; ++hi) {
            const std::size_t i = std::size_t(2 * ch + hi);
            auto *label = new QLabel(QStringLiteral("%1 %2").arg(QLatin1String(kChannelNames[ch]), hi ? tr("high") : tr("low")), this);
            m_sliders[i] = new QSlider(Qt::Horizontal, this);
            m_sliders[i]->setRange(0, 255);
            m_spins[i] = new QSpinBox(this);
            m_spins[i]->setRange(0, 255);
            grid->addWidget(label, int(i), 0);
            grid->addWidget(m_sliders[i], int(i), 1);
            grid->addWidget(m_spins[i], int(i), 2);
            connect(m_sliders[i], &QSlider::valueChanged, m_spins[i], &QSpinBox::setValue);
            connect(m_spins[i], qOverload<int>(&QSpinBox::valueChanged), m_sliders[i], &QSlider::setValue);
            connect(m_spins[i], qOverload<int>(&QSpinBox::valueChanged), this, [this, ch, hi](int v) {
                const int k = selectedClass();
                if (m_updating || k < 0)
                    return;
                ColorThresholds next = m_thresholds;
                ColorClass &c = next.classes[std::size_t(k)];
                (hi ? c.high : c.low)[std::size_t(ch)] = static_cast<std::uint8_t>(v);
                if (c != m_thresholds.classes[std::size_t(k)])
                    applyEdit(next);
            });
        }
    }

    m_maskBox = new QCheckBox(tr("Mask"), this);
    m_maskBox->setToolTip(tr("Show the mask of the selected class: its pixels white, the rest black"));
    connect(m_maskBox, &QCheckBox::toggled, this, &CameraTuningPanel::setMaskView);
    m_overlayBox = new QCheckBox(tr("Overlays"), this);
    m_overlayBox->setChecked(true);
    connect(m_overlayBox, &QCheckBox::toggled, m_view, &CameraImageView::setOverlays);

    m_undoButton = new QPushButton(tr("Undo"), this);
    connect(m_undoButton, &QPushButton::clicked, this, [this] { undo(); });
    auto *load = new QPushButton(tr("Load…"), this);
    connect(load, &QPushButton::clicked, this, [this] {
        const QString f = QFileDialog::getOpenFileName(this, tr("Load thresholds"), QString(), tr("JSON (*.json)"));
        if (!f.isEmpty())
            loadThresholds(f);
    });
    auto *save = new QPushButton(tr("Save…"), this);
    connect(save, &QPushButton::clicked, this, [this] {
        const QString f = QFileDialog::getSaveFileName(this, tr("Save thresholds"), m_path, tr("JSON (*.json)"));
        if (!f.isEmpty())
            saveThresholds(f);
    });
    auto *revertButton = new QPushButton(tr("Revert"), this);
    connect(revertButton, &QPushButton::clicked, this, &CameraTuningPanel::revert);
    revertButton->setToolTip(tr("Back to the thresholds last loaded or saved"));
    auto *buttons = twoColumns();
    addPair(buttons, 0, m_undoButton, revertButton);
    addPair(buttons, 1, load, save);

    m_calibBox = new QCheckBox(tr("Calibration mode"), this);
    connect(m_calibBox, &QCheckBox::toggled, this, &CameraTuningPanel::setCalibrationMode);
    m_fieldPoint = new QComboBox(this);
    for (const auto &fp : fieldPoints())
        m_fieldPoint->addItem(fp.first);
    m_fieldPoint->setToolTip(tr("The field point the next click on the image is"));
    shrinkable(m_fieldPoint);
    auto *fit = new QPushButton(tr("Fit"), this);
    connect(fit, &QPushButton::clicked, this, [this] { fitCalibration(); });
    auto *clear = new QPushButton(tr("Clear points"), this);
    connect(clear, &QPushButton::clicked, this, [this] {
        m_calibField.clear();
        m_calibPixels.clear();
        m_view->setClickedPoints({});
    });
    m_calibLabel = new QLabel(tr("click field points on the image, then Fit"), this);
    m_calibLabel->setWordWrap(true);
    fit->setToolTip(tr("Fit the camera's pose to the clicked field points (at least 4)"));
    auto *calibRow = twoColumns();
    addPair(calibRow, 0, fit, clear);

    auto *lens = new QPushButton(tr("Lens from chessboards…"), this);
    lens->setObjectName(QStringLiteral("lensFromChessboard"));
    lens->setToolTip(tr("Intrinsics and distortion from photos of a printed chessboard in a folder "
                        "(what `ssl-station calibrate` does); then click field points and Fit for the pose"));
    m_boardEdit = new QLineEdit(QStringLiteral("9x6"), this);
    m_boardEdit->setToolTip(tr("Inner corners of the board, columns x rows"));
    m_boardEdit->setMaximumWidth(kBoardEditWidth_px);
    m_squareSpin = new QDoubleSpinBox(this);
    m_squareSpin->setRange(1.0, 1000.0);
    m_squareSpin->setDecimals(1);
    m_squareSpin->setValue(30.0);
    m_squareSpin->setSuffix(tr(" mm"));
    m_squareSpin->setToolTip(tr("Side of one square"));
    if (!m_folderPicker)
        m_folderPicker = [this] { return QFileDialog::getExistingDirectory(this, tr("Folder of chessboard images")); };
    connect(lens, &QPushButton::clicked, this, [this] {
        const QString folder = m_folderPicker ? m_folderPicker() : QString();
        if (!folder.isEmpty())
            calibrateLens(folder);
    });
    // The board and square size on a row of their own, under the button: one
    // row of all three is wider than the side column and squeezed the sliders.
    auto *lensRow = new QHBoxLayout;
    lensRow->addWidget(new QLabel(tr("Board"), this));
    lensRow->addWidget(m_boardEdit);
    lensRow->addWidget(new QLabel(tr("Square"), this));
    lensRow->addWidget(m_squareSpin, 1);

    m_autoButton = new QPushButton(tr("Auto-calibrate"), this);
    m_autoButton->setObjectName(QStringLiteral("autoCalibrate"));
    m_autoButton->setToolTip(tr("Auto-calibrate colours: find the carpet and the marker colours in the next %1 "
                                "frames by themselves (robot patterns confirmed by their geometry); preview the "
                                "masks, then Apply")
                                 .arg(kAutoCalibrationFrames));
    m_autoPattern = new QComboBox(this);
    m_autoPattern->addItem(tr("SSL patterns"));
    m_autoPattern->addItem(tr("thesis pattern"));
    m_autoPattern->setToolTip(tr("The robots' pattern the calibration looks for"));
    shrinkable(m_autoPattern);
    connect(m_autoButton, &QPushButton::clicked, this, [this] {
        startAutoCalibration(m_autoPattern->currentIndex() == 1 ? PatternScheme::Thesis : PatternScheme::SslStandard);
    });
    m_applyAuto = new QPushButton(tr("Apply"), this);
    m_applyAuto->setObjectName(QStringLiteral("applyAutoCalibration"));
    m_discardAuto = new QPushButton(tr("Discard"), this);
    m_discardAuto->setToolTip(tr("Drop the proposed thresholds (nothing was applied)"));
    connect(m_applyAuto, &QPushButton::clicked, this, [this] { applyAutoCalibration(); });
    connect(m_discardAuto, &QPushButton::clicked, this, &CameraTuningPanel::discardAutoCalibration);
    m_applyAuto->setEnabled(false);
    m_discardAuto->setEnabled(false);
    m_seedMode = new QComboBox(this);
    m_seedMode->setObjectName(QStringLiteral("autoCalibrationSeed"));
    m_seedMode->addItem(tr("click: samples"));
    m_seedMode->addItem(tr("click seeds: ball"));
    m_seedMode->addItem(tr("click seeds: robot"));
    shrinkable(m_seedMode);
    m_seedMode->setToolTip(tr("During the preview, when a class is missing or warned: click the ball or a robot "
                              "in the view to seed its class"));
    m_seedMode->setEnabled(false);
    m_autoLabel = new QLabel(this);
    m_autoLabel->setWordWrap(true);
    m_onlineBox = new QCheckBox(tr("Follow daylight"), this);
    m_onlineBox->setObjectName(QStringLiteral("onlineColorUpdate"));
    m_onlineBox->setToolTip(tr("Slow online colour update: the classes and the overall brightness follow the light, from the dots of "
                               "identified robots, the ball and the carpet; no class moves onto the carpet"));
    connect(m_onlineBox, &QCheckBox::toggled, this, [this](bool on) {
        m_onlineTouched = true;
        Q_EMIT onlineColorUpdateChanged(on);
    });
    m_exposureBox = new QCheckBox(tr("Auto exposure"), this);
    m_exposureBox->setObjectName(QStringLiteral("autoExposure"));
    m_exposureBox->setToolTip(tr("The station steers the camera's exposure so the carpet stays as bright as when the colours "
                                 "were calibrated and the markers below 255 (a camera that cannot set it says so below)"));
    connect(m_exposureBox, &QCheckBox::toggled, this, [this](bool on) {
        m_exposureTouched = true;
        Q_EMIT autoExposureChanged(on);
    });
    auto *autoGrid = twoColumns();
    addPair(autoGrid, 0, m_autoButton, m_autoPattern);
    addPair(autoGrid, 1, m_applyAuto, m_discardAuto);
    autoGrid->addWidget(m_seedMode, 2, 0, 1, 2);

    m_cameraLabel = new QLabel(tr("no camera"), this);
    m_cameraLabel->setWordWrap(true);
    m_statusLabel = new QLabel(this);
    m_statusLabel->setWordWrap(true);

    auto *side = new QVBoxLayout;
    auto *title = new QLabel(tr("<b>Colour classes</b> — click or drag on the image to widen, shift-click to exclude"), this);
    title->setWordWrap(true);
    side->addWidget(title);
    side->addWidget(m_classes);
    side->addLayout(grid);
    auto *views = new QHBoxLayout;
    views->addWidget(m_maskBox);
    views->addWidget(m_overlayBox);
    views->addStretch(1);
    side->addLayout(views);
    side->addLayout(buttons);
    side->addSpacing(8);
    side->addLayout(autoGrid);
    side->addWidget(m_autoLabel);
    auto *daylight = new QHBoxLayout;
    daylight->addWidget(m_onlineBox);
    daylight->addWidget(m_exposureBox);
    daylight->addStretch(1);
    side->addLayout(daylight);
    side->addSpacing(8);
    side->addWidget(m_calibBox);
    side->addWidget(m_fieldPoint);
    side->addLayout(calibRow);
    side->addWidget(lens);
    side->addLayout(lensRow);
    side->addWidget(m_calibLabel);
    side->addSpacing(8);
    side->addWidget(new QLabel(tr("<b>Camera</b>"), this));
    side->addWidget(m_cameraLabel);
    side->addStretch(1);
    side->addWidget(m_statusLabel);
    auto *sideWidget = new QWidget;
    sideWidget->setLayout(side);
    // The side column scrolls instead of squeezing its controls when the dock
    // is shorter than the column (a 768-pixel screen); never narrower than
    // its widest row, so a slider never overlaps its spin box.
    auto *sideScroll = new QScrollArea(this);
    sideScroll->setObjectName(QStringLiteral("cameraControls"));
    sideScroll->setWidget(sideWidget);
    sideScroll->setWidgetResizable(true);
    sideScroll->setFrameShape(QFrame::NoFrame);
    sideScroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    const int scrollBar = sideScroll->style()->pixelMetric(QStyle::PM_ScrollBarExtent);
    sideScroll->setFixedWidth(std::max(kSideWidth_px, sideWidget->minimumSizeHint().width() + scrollBar + 2));

    auto *layout = new QHBoxLayout(this);
    layout->addWidget(m_view, 1);
    layout->addWidget(sideScroll);
}

int CameraTuningPanel::selectedClass() const
{
    const int row = m_classes->currentRow();
    return row >= 0 && row < int(m_thresholds.classes.size()) ? row : -1;
}

void CameraTuningPanel::selectClass(int index)
{
    m_classes->setCurrentRow(index);
}

void CameraTuningPanel::setThresholds(const ColorThresholds &thresholds)
{
    m_thresholds = m_saved = thresholds;
    m_undo.clear();
    refreshClassControls();
    refreshMask();
}

void CameraTuningPanel::setCalibration(const CameraCalibration &calibration)
{
    m_calibration = calibration;
    m_view->setCalibration(calibration);
    updateFieldModel();
}

void CameraTuningPanel::applyEdit(const ColorThresholds &next)
{
    m_undo.push_back(m_thresholds);
    if (m_undo.size() > kMaxUndo)
        m_undo.erase(m_undo.begin());
    m_thresholds = next;
    refreshClassControls();
    refreshMask();
    Q_EMIT thresholdsChanged(m_thresholds);
}

bool CameraTuningPanel::undo()
{
    if (m_undo.empty())
        return false;
    m_thresholds = m_undo.back();
    m_undo.pop_back();
    refreshClassControls();
    refreshMask();
    Q_EMIT thresholdsChanged(m_thresholds);
    return true;
}

void CameraTuningPanel::revert()
{
    if (m_thresholds == m_saved)
        return;
    applyEdit(m_saved);
    m_status = tr("reverted to the last loaded or saved thresholds");
    m_statusLabel->setText(m_status);
}

bool CameraTuningPanel::loadThresholds(const QString &path)
{
    const ThresholdsLoad load = ThresholdsFile::load(path);
    if (!load.thresholds) {
        m_status = load.error; // the last good thresholds stay
        m_statusLabel->setText(m_status);
        return false;
    }
    m_path = path;
    m_saved = *load.thresholds;
    applyEdit(*load.thresholds);
    m_status = tr("loaded %1").arg(path);
    m_statusLabel->setText(m_status);
    return true;
}

bool CameraTuningPanel::saveThresholds(const QString &path)
{
    const QString error = ThresholdsFile::save(m_thresholds, path);
    if (!error.isEmpty()) {
        m_status = error;
        m_statusLabel->setText(m_status);
        return false;
    }
    m_path = path;
    m_saved = m_thresholds;
    m_status = tr("saved %1").arg(path);
    m_statusLabel->setText(m_status);
    return true;
}

QString CameraTuningPanel::statusText() const
{
    return m_status;
}

void CameraTuningPanel::refreshClassControls()
{
    m_updating = true;
    const int row = m_classes->currentRow();
    if (m_classes->count() != int(m_thresholds.classes.size())) {
        m_classes->clear();
        for (const ColorClass &c : m_thresholds.classes) {
            auto *item = new QListWidgetItem(c.name, m_classes);
            QPixmap swatch(12, 12);
            swatch.fill(QColor(c.displayRgb[0], c.displayRgb[1], c.displayRgb[2]));
            item->setIcon(QIcon(swatch));
        }
        m_classes->setCurrentRow(row >= 0 && row < m_classes->count() ? row : 0);
    }
    const int k = selectedClass();
    for (std::size_t i = 0; i < 6; ++i) {
        const bool hi = i % 2 == 1;
        const std::size_t ch = i / 2;
        const int v = k < 0 ? 0 : (hi ? m_thresholds.classes[std::size_t(k)].high : m_thresholds.classes[std::size_t(k)].low)[ch];
        m_spins[i]->setValue(v);
        m_sliders[i]->setValue(v);
        m_spins[i]->setEnabled(k >= 0);
        m_sliders[i]->setEnabled(k >= 0);
    }
    m_undoButton->setEnabled(!m_undo.empty());
    m_updating = false;
}

void CameraTuningPanel::refreshMask()
{
    const int k = selectedClass();
    if (m_snapshot.image.empty() || k < 0) {
        m_mask.release();
    } else {
        // Just the selected class, so a box shows whether or not a class before it claims the colours.
        ColorThresholds one;
        one.classes = {m_thresholds.classes[std::size_t(k)]};
        // As the segmenter sees the pixels: divided by the camera's brightness gain.
        cv::Mat normalised, ycrcb;
        BrightnessModel::normaliseBgr(m_snapshot.image, normalised,
                                      m_thresholds.brightness.tiles(m_snapshot.image.cols, m_snapshot.image.rows));
        cv::cvtColor(normalised, ycrcb, cv::COLOR_BGR2YCrCb);
        const ColorClass &c = one.classes.front();
        cv::inRange(ycrcb, cv::Scalar(c.low[0], c.low[1], c.low[2]), cv::Scalar(c.high[0], c.high[1], c.high[2]), m_mask);
    }
    showMask();
}

void CameraTuningPanel::showMask()
{
    // A pending auto-calibration's preview wins over the class mask.
    m_view->setMask(!m_previewView.empty() ? m_previewView : m_maskBox->isChecked() ? m_mask : cv::Mat());
}

void CameraTuningPanel::setMaskView(bool on)
{
    if (m_maskBox->isChecked() != on)
        m_maskBox->setChecked(on);
    showMask();
}

QString CameraTuningPanel::cameraText() const
{
    return m_cameraLabel->text();
}

void CameraTuningPanel::showSnapshot(const VisionSnapshot &snapshot)
{
    m_snapshot = snapshot;
    m_view->setSnapshot(snapshot, m_thresholds);
    const StageTimings &t = snapshot.result.timings;
    const CaptureWorker::Status &s = snapshot.status;
    const char *state = "";
    switch (s.state) {
    case CaptureWorker::Status::State::Starting: state = "starting"; break;
    case CaptureWorker::Status::State::Running: state = "running"; break;
    case CaptureWorker::Status::State::Retrying: state = "retrying"; break;
    case CaptureWorker::Status::State::Ended: state = "ended"; break;
    case CaptureWorker::Status::State::Stopped: state = "stopped"; break;
    }
    QString text = tr("camera %1: %2, %3 fps, %4 frames, %5 dropped\n"
                      "ms: convert %6, segment %7, regions %8, identify %9, total %10\n"
                      "%11 blobs, %12 robots, %13 balls")
                       .arg(snapshot.cameraId)
                       .arg(QLatin1String(state))
                       .arg(s.fps, 0, 'f', 1)
                       .arg(s.frames)
                       .arg(s.dropped)
                       .arg(t.convert_ms, 0, 'f', 2)
                       .arg(t.segment_ms, 0, 'f', 2)
                       .arg(t.regions_ms, 0, 'f', 2)
                       .arg(t.identify_ms, 0, 'f', 2)
                       .arg(t.total_ms, 0, 'f', 2)
                       .arg(snapshot.result.blobs.size())
                       .arg(snapshot.result.detections.robots.size())
                       .arg(snapshot.result.detections.balls.size());
    const OnlineUpdateStatus &o = snapshot.result.online;
    if (o.enabled)
        text += tr("\nfollowing daylight: gain ×%1, classes moved up to %2 levels, %3 steps refused (carpet), %4 ms/frame")
                    .arg(o.gain, 0, 'f', 3)
                    .arg(o.maxOffset())
                    .arg(o.refused)
                    .arg(o.meanPerFrame_ms, 0, 'f', 3);
    const ExposureStatus &x = snapshot.result.exposure;
    if (x.enabled)
        text += x.supported ? tr("\nauto exposure: ×%1 (carpet %2 for %3)")
                                  .arg(x.exposure, 0, 'f', 3)
                                  .arg(x.carpetY, 0, 'f', 0)
                                  .arg(x.referenceCarpetY, 0, 'f', 0)
                            : tr("\nauto exposure: %1").arg(x.message);
    if (!m_exposureTouched && m_exposureBox->isChecked() != x.enabled) {
        const QSignalBlocker block(m_exposureBox);
        m_exposureBox->setChecked(x.enabled);
    }
    if (!m_onlineTouched && m_onlineBox->isChecked() != o.enabled) {
        // The engine's state (a vision config file may switch it on) until the operator clicks.
        const QSignalBlocker block(m_onlineBox);
        m_onlineBox->setChecked(o.enabled);
    }
    if (!s.lastError.isEmpty())
        text += tr("\nlast error: %1").arg(s.lastError);
    m_cameraLabel->setText(text);
    feedAutoCalibration();
    refreshMask();
}

bool CameraTuningPanel::startAutoCalibration(PatternScheme scheme, int frames)
{
    if (!m_calibration.isValid()) {
        m_status = tr("auto-calibration needs the camera's calibration with its pose (calibration mode: click "
                      "field points, Fit)");
        m_statusLabel->setText(m_status);
        return false;
    }
    AutoColorCalibrator::Options o;
    o.scheme = scheme;
    o.config.blueScheme = o.config.yellowScheme = scheme;
    m_autoCalibrator = std::make_unique<AutoColorCalibrator>(m_calibration, o);
    m_autoFramesLeft = std::max(1, frames);
    m_autoReport.reset();
    m_previewLabels.release();
    m_applyAuto->setEnabled(false);
    m_discardAuto->setEnabled(false);
    m_seedMode->setCurrentIndex(0);
    m_seedMode->setEnabled(false);
    m_autoLabel->setText(tr("collecting %1 frames…").arg(m_autoFramesLeft));
    return true;
}

void CameraTuningPanel::feedAutoCalibration()
{
    if (m_autoFramesLeft <= 0 || !m_autoCalibrator || m_snapshot.image.empty())
        return;
    const auto &k = m_calibration.intrinsics();
    cv::Mat full = m_snapshot.image;
    if (full.cols != k.width_px || full.rows != k.height_px)
        cv::resize(m_snapshot.image, full, cv::Size(k.width_px, k.height_px), 0, 0, cv::INTER_LINEAR);
    QString error;
    if (!m_autoCalibrator->addFrame(full, &error)) {
        m_autoFramesLeft = 0;
        m_autoLabel->setText(tr("auto-calibration stopped: %1").arg(error));
        return;
    }
    if (--m_autoFramesLeft > 0) {
        m_autoLabel->setText(tr("collecting: %1 frames to go").arg(m_autoFramesLeft));
        return;
    }
    // The calibrator stays until Apply or Discard: a seed clicked on the
    // previewed (last) frame redoes the calibration with it.
    m_previewImage = full;
    m_autoReport = m_autoCalibrator->calibrate();
    showAutoReport();
}

void CameraTuningPanel::showAutoReport()
{
    m_seedMode->setEnabled(true);
    m_discardAuto->setEnabled(true);
    if (!m_autoReport->thresholds) {
        m_applyAuto->setEnabled(false);
        refreshPreview();
        m_autoLabel->setText(tr("auto-calibration failed: %1\n(a robot clicked as a seed may help)").arg(m_autoReport->error));
        return;
    }
    refreshPreview();
    m_applyAuto->setEnabled(true);
    m_autoLabel->setText(tr("preview (not applied yet):\n%1").arg(m_autoReport->summaryText()));
}

bool CameraTuningPanel::seedAutoCalibration(Seed role, const QPointF &imagePixel)
{
    if (!m_autoCalibrator || m_autoFramesLeft > 0 || !m_autoReport || role == Seed::None) {
        m_autoLabel->setText(tr("a seed needs an auto-calibration preview (Auto-calibrate colours first)"));
        return false;
    }
    QString error;
    if (!m_autoCalibrator->addSeed(role == Seed::Ball ? AutoColorCalibrator::SeedRole::Ball
                                                      : AutoColorCalibrator::SeedRole::Robot,
                                   Eigen::Vector2d(imagePixel.x(), imagePixel.y()), &error)) {
        m_autoLabel->setText(tr("seed not used: %1\n%2").arg(error, m_autoReport->thresholds ? m_autoReport->summaryText() : m_autoReport->error));
        return false;
    }
    m_autoReport = m_autoCalibrator->calibrate();
    showAutoReport();
    return true;
}

void CameraTuningPanel::setSeedMode(Seed role) { m_seedMode->setCurrentIndex(int(role)); }

QString CameraTuningPanel::autoCalibrationText() const { return m_autoLabel->text(); }

void CameraTuningPanel::refreshPreview()
{
    if (!m_autoReport || !m_autoReport->thresholds || m_previewImage.empty()) {
        m_previewLabels.release();
        m_previewView.release();
        showMask();
        return;
    }
    const ColorThresholds &t = *m_autoReport->thresholds;
    const ColorLut lut(t);
    const BrightnessModel::Tiles gain = t.brightness.tiles(m_previewImage.cols, m_previewImage.rows);
    ColorSegmenter::labels(m_previewImage, ImageFormat::Bgr, lut, m_previewLabels, &gain);
    // Every class in its display colour over a darkened frame (what the mask view shows).
    cv::Mat view = m_previewImage * 0.35;
    for (int y = 0; y < m_previewLabels.rows; ++y) {
        const std::uint8_t *l = m_previewLabels.ptr<std::uint8_t>(y);
        cv::Vec3b *v = view.ptr<cv::Vec3b>(y);
        for (int x = 0; x < m_previewLabels.cols; ++x)
            if (l[x]) {
                const auto &rgb = t.classes[std::size_t(l[x] - 1)].displayRgb;
                v[x] = cv::Vec3b(rgb[2], rgb[1], rgb[0]);
            }
    }
    m_previewView = view;
    showMask();
}

bool CameraTuningPanel::applyAutoCalibration()
{
    if (!m_autoReport || !m_autoReport->thresholds)
        return false;
    const ColorThresholds next = *m_autoReport->thresholds;
    discardAutoCalibration();
    applyEdit(next);
    m_status = tr("applied the automatic colour calibration (Undo goes back)");
    m_statusLabel->setText(m_status);
    return true;
}

void CameraTuningPanel::discardAutoCalibration()
{
    m_autoReport.reset();
    m_autoCalibrator.reset();
    m_autoFramesLeft = 0;
    m_previewImage.release();
    m_applyAuto->setEnabled(false);
    m_discardAuto->setEnabled(false);
    m_seedMode->setCurrentIndex(0);
    m_seedMode->setEnabled(false);
    m_autoLabel->clear();
    refreshPreview();
}

void CameraTuningPanel::sample(const QRect &box, bool exclude)
{
    const int k = selectedClass();
    if (k < 0 || m_snapshot.image.empty())
        return;
    const double s = m_snapshot.scale > 0.0 ? m_snapshot.scale : 1.0;
    const cv::Rect bounds(0, 0, m_snapshot.image.cols, m_snapshot.image.rows);
    const cv::Rect r = cv::Rect(int(std::floor(box.left() * s)), int(std::floor(box.top() * s)),
                                std::max(1, int(std::lround(box.width() * s))), std::max(1, int(std::lround(box.height() * s)))) &
                       bounds;
    if (r.empty())
        return;
    cv::Mat normalised, ycrcb;
    BrightnessModel::normaliseBgr(m_snapshot.image(r), normalised,
                                  m_thresholds.brightness.tiles(m_snapshot.image.cols, m_snapshot.image.rows), r.tl());
    cv::cvtColor(normalised, ycrcb, cv::COLOR_BGR2YCrCb);
    ColorThresholds next = m_thresholds;
    ColorClass &c = next.classes[std::size_t(k)];
    for (int y = 0; y < ycrcb.rows; ++y)
        for (int x = 0; x < ycrcb.cols; ++x) {
            const cv::Vec3b v = ycrcb.at<cv::Vec3b>(y, x);
            if (exclude)
                c.exclude(v[0], v[1], v[2]);
            else
                c.widen(v[0], v[1], v[2]);
        }
    if (next != m_thresholds) {
        applyEdit(next);
        m_status = tr("%1 %2 by %3 pixel(s)").arg(c.name, exclude ? tr("shrunk") : tr("widened")).arg(r.area());
        m_statusLabel->setText(m_status);
    }
}

void CameraTuningPanel::onSampled(const QRect &box, Qt::KeyboardModifiers modifiers)
{
    if (m_autoCalibrator && m_autoReport && m_seedMode->currentIndex() > 0) {
        const double s = m_snapshot.scale > 0.0 ? m_snapshot.scale : 1.0;
        seedAutoCalibration(Seed(m_seedMode->currentIndex()), QPointF(box.center()) * s);
        return;
    }
    if (m_calibrating) {
        const int i = m_fieldPoint->currentIndex();
        const auto points = fieldPoints();
        if (i < 0 || i >= int(points.size()))
            return;
        addCalibrationPoint(points[std::size_t(i)].second, box.center());
        m_fieldPoint->setCurrentIndex((i + 1) % m_fieldPoint->count());
        return;
    }
    sample(box, modifiers.testFlag(Qt::ShiftModifier));
}

void CameraTuningPanel::setCalibrationMode(bool on)
{
    m_calibrating = on;
    if (m_calibBox->isChecked() != on)
        m_calibBox->setChecked(on);
    updateFieldModel();
}

void CameraTuningPanel::addCalibrationPoint(const Eigen::Vector3d &field, const QPointF &pixel)
{
    m_calibField.push_back(field);
    m_calibPixels.emplace_back(pixel.x(), pixel.y());
    std::vector<QPointF> shown;
    for (const auto &p : m_calibPixels)
        shown.emplace_back(p.x(), p.y());
    m_view->setClickedPoints(shown);
    m_calibLabel->setText(tr("%1 point(s) clicked").arg(m_calibPixels.size()));
}

bool CameraTuningPanel::fitCalibration()
{
    QString error;
    CameraCalibration next = m_calibration;
    const auto rms = next.fitExtrinsics(m_calibField, m_calibPixels, &error);
    if (!rms) {
        m_calibLabel->setText(tr("fit failed: %1").arg(error)); // the old calibration stays
        return false;
    }
    m_reprojection_px = *rms;
    m_calibration = next;
    m_view->setCalibration(next);
    m_calibLabel->setText(tr("fitted on %1 points: reprojection error %2 px (RMS)")
                              .arg(m_calibPixels.size())
                              .arg(*rms, 0, 'f', 2));
    updateFieldModel();
    Q_EMIT calibrationChanged(m_calibration.cameraId(), m_calibration);
    return true;
}

void CameraTuningPanel::setChessboard(const QString &board, double square_mm)
{
    m_boardEdit->setText(board);
    m_squareSpin->setValue(square_mm);
}

QString CameraTuningPanel::lensText() const
{
    return m_calibLabel->text();
}

bool CameraTuningPanel::calibrateLens(const QString &folderOrPattern)
{
    vision::ChessboardCalibrator::Options options;
    QString error;
    if (!vision::ChessboardCalibrator::parseBoard(m_boardEdit->text(), options.board, &error)) {
        m_calibLabel->setText(tr("lens: %1").arg(error));
        return false;
    }
    options.square_m = m_squareSpin->value() / 1000.0;
    const QStringList files = vision::ChessboardCalibrator::listImages(folderOrPattern, &error);
    if (files.isEmpty()) {
        m_calibLabel->setText(tr("lens: %1").arg(error));
        return false;
    }
    QApplication::setOverrideCursor(Qt::WaitCursor);
    const vision::ChessboardCalibrator::Result r = vision::ChessboardCalibrator::calibrate(files, options);
    QApplication::restoreOverrideCursor();
    if (!r.ok) {
        m_calibLabel->setText(tr("lens: %1").arg(r.error)); // the old calibration stays
        return false;
    }
    const bool hadPose = m_calibration.isValid();
    CameraCalibration next(m_calibration.cameraId(), r.intrinsics);
    QString pose;
    bool complete = false;
    if (m_calibField.size() >= 4) {
        QString fitError;
        const auto rms = next.fitExtrinsics(m_calibField, m_calibPixels, &fitError);
        complete = rms.has_value();
        if (rms) {
            m_reprojection_px = *rms;
            pose = tr("pose refitted on %1 points: %2 px (RMS)").arg(m_calibPixels.size()).arg(*rms, 0, 'f', 2);
        } else {
            pose = tr("pose refit failed: %1").arg(fitError);
        }
    } else {
        pose = tr("no pose yet: click ≥ 4 field points, then Fit");
    }
    m_lensRms_px = r.rms_px;
    m_calibration = next;
    m_view->setCalibration(next);
    updateFieldModel();
    QString text = tr("lens from %1 of %2 images: RMS reprojection error %3 px; fx %4 fy %5 cx %6 cy %7 px, k1 %8; %9")
                       .arg(r.views)
                       .arg(r.images.size())
                       .arg(r.rms_px, 0, 'f', 3)
                       .arg(r.intrinsics.fx, 0, 'f', 1)
                       .arg(r.intrinsics.fy, 0, 'f', 1)
                       .arg(r.intrinsics.cx, 0, 'f', 1)
                       .arg(r.intrinsics.cy, 0, 'f', 1)
                       .arg(r.intrinsics.k1, 0, 'f', 4)
                       .arg(pose);
    if (!r.notFound().isEmpty())
        text += tr("; no board in %1 image(s)").arg(r.notFound().size());
    m_calibLabel->setText(text);
    // The engine keeps a working calibration until this one has a pose too.
    if (complete || !hadPose)
        Q_EMIT calibrationChanged(m_calibration.cameraId(), m_calibration);
    return true;
}

std::vector<std::pair<QString, Eigen::Vector3d>> CameraTuningPanel::fieldPoints() const
{
    const double hl = m_field.halfLength(), hw = m_field.halfWidth();
    const double d = m_field.defenseAreaDepth_m, w = 0.5 * m_field.defenseAreaWidth_m;
    std::vector<std::pair<QString, Eigen::Vector3d>> out{
        {tr("corner −x −y"), {-hl, -hw, 0}},     {tr("corner −x +y"), {-hl, hw, 0}},
        {tr("halfway −y"), {0, -hw, 0}},         {tr("halfway +y"), {0, hw, 0}},
        {tr("corner +x −y"), {hl, -hw, 0}},      {tr("corner +x +y"), {hl, hw, 0}},
        {tr("centre"), {0, 0, 0}},               {tr("defence −x, −y front"), {-hl + d, -w, 0}},
        {tr("defence −x, +y front"), {-hl + d, w, 0}}, {tr("defence +x, −y front"), {hl - d, -w, 0}},
        {tr("defence +x, +y front"), {hl - d, w, 0}},
    };
    return out;
}

void CameraTuningPanel::updateFieldModel()
{
    std::vector<std::vector<QPointF>> lines;
    if (m_calibration.isValid()) {
        auto addLine = [&](const std::vector<Eigen::Vector2d> &pts) {
            std::vector<QPointF> poly;
            for (const auto &p : pts) {
                const auto px = m_calibration.fieldToPixel({p.x(), p.y(), 0.0});
                if (px)
                    poly.emplace_back(px->x(), px->y());
            }
            if (poly.size() > 1)
                lines.push_back(poly);
        };
        for (const auto &s : m_field.lineSegments()) {
            std::vector<Eigen::Vector2d> pts;
            for (int i = 0; i <= kFieldModelSamples; ++i)
                pts.push_back(s.a + (s.b - s.a) * (double(i) / kFieldModelSamples));
            addLine(pts);
        }
        for (const auto &a : m_field.arcs()) {
            std::vector<Eigen::Vector2d> pts;
            for (int i = 0; i <= 4 * kFieldModelSamples; ++i) {
                const double t = a.from_rad + (a.to_rad - a.from_rad) * i / (4.0 * kFieldModelSamples);
                pts.push_back(a.center + a.radius_m * Eigen::Vector2d(std::cos(t), std::sin(t)));
            }
            addLine(pts);
        }
    }
    m_view->setFieldModel(lines);
}

} // namespace ssl::widgets
