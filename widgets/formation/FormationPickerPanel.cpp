#include "widgets/formation/FormationPickerPanel.h"

#include "ai/formation/FormationSolver.h"
#include "ai/formation/FormationTemplateFile.h"
#include "ai/formation/HungarianAssignment.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

#include <chrono>

namespace ssl::widgets {

using namespace ssl::ai;

namespace {
constexpr double kArrivalGap_m = 0.02; // targets this much wider apart than the planner's clearance
constexpr const char *kAsDrawn = "as_drawn"; // custom points kept where drawn, optimal assignment only

enum Column { ColMethod, ColTotal, ColMax, ColSpacing, ColTime, ColToFormation, ColCount };

FormationShape solverShape(FormationPickerPanel::Shape s)
{
    switch (s) {
    case FormationPickerPanel::Shape::Line:
        return FormationShape::Line;
    case FormationPickerPanel::Shape::Circle:
        return FormationShape::Circle;
    default:
        return FormationShape::Template;
    }
}
} // namespace

FormationPickerPanel::FormationPickerPanel(QWidget *parent) : QWidget(parent)
{
    qRegisterMetaType<std::vector<ssl::ai::FormationRobot>>();
    qRegisterMetaType<std::vector<ssl::ai::FormationPreview>>();
    qRegisterMetaType<ssl::ai::FormationIntent>();

    auto *robotsBox = new QGroupBox(tr("Robots"));
    m_robotList = new QListWidget;
    auto *rl = new QVBoxLayout(robotsBox);
    rl->addWidget(m_robotList);

    auto *shapeBox = new QGroupBox(tr("Shape and constraints"));
    m_shape = new QComboBox;
    m_shape->addItems({tr("Line"), tr("Circle"), tr("Template file"), tr("Custom (field view)")});
    m_templateLabel = new QLabel(tr("no template"));
    m_loadTemplate = new QPushButton(tr("Load template…"));
    m_minSpacing = new QDoubleSpinBox;
    m_minSpacing->setRange(0.0, 5.0);
    m_minSpacing->setDecimals(3);
    m_minSpacing->setSingleStep(0.01);
    m_minSpacing->setSuffix(QStringLiteral(" m"));
    m_minSpacing->setValue(FormationRequest::kDefaultMinSpacing_m);
    m_maxSpeed = new QDoubleSpinBox;
    m_maxSpeed->setRange(0.1, 6.0);
    m_maxSpeed->setSuffix(QStringLiteral(" m/s"));
    m_maxSpeed->setValue(m_limits.maxSpeed);
    m_maxAcceleration = new QDoubleSpinBox;
    m_maxAcceleration->setRange(0.1, 20.0);
    m_maxAcceleration->setSuffix(QStringLiteral(" m/s²"));
    m_maxAcceleration->setValue(m_limits.maxAcceleration);
    auto *form = new QFormLayout(shapeBox);
    form->addRow(tr("Shape"), m_shape);
    auto *templateRow = new QHBoxLayout;
    templateRow->addWidget(m_templateLabel, 1);
    templateRow->addWidget(m_loadTemplate);
    form->addRow(tr("Template"), templateRow);
    form->addRow(tr("Min spacing"), m_minSpacing);
    form->addRow(tr("Max speed"), m_maxSpeed);
    form->addRow(tr("Max acceleration"), m_maxAcceleration);

    auto *methodsBox = new QGroupBox(tr("Methods to compare"));
    m_methodBox = methodsBox;
    new QVBoxLayout(methodsBox);

    m_table = new QTableWidget(0, ColCount);
    m_table->setHorizontalHeaderLabels({tr("method"), tr("total m"), tr("max m"), tr("min gap m"), tr("solve ms"),
                                        tr("to formation s")});
    m_table->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    m_table->horizontalHeader()->setStretchLastSection(true);
    m_table->verticalHeader()->hide();
    m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_table->setSelectionBehavior(QAbstractItemView::SelectRows);

    m_chosen = new QComboBox;
    m_execute = new QPushButton(tr("Execute"));
    m_cancel = new QPushButton(tr("Cancel"));
    m_status = new QLabel;
    m_status->setWordWrap(true);
    auto *actions = new QHBoxLayout;
    actions->addWidget(new QLabel(tr("Method")));
    actions->addWidget(m_chosen, 1);
    actions->addWidget(m_execute);
    actions->addWidget(m_cancel);

    auto *left = new QVBoxLayout;
    left->addWidget(robotsBox, 1);
    left->addWidget(shapeBox);
    left->addWidget(methodsBox);
    auto *right = new QVBoxLayout;
    right->addWidget(m_table, 1);
    right->addLayout(actions);
    right->addWidget(m_status);
    auto *top = new QHBoxLayout(this);
    top->addLayout(left, 2);
    top->addLayout(right, 3);

    connect(m_robotList, &QListWidget::itemChanged, this, [this] {
        if (!m_updating)
            recompute();
    });
    connect(m_shape, qOverload<int>(&QComboBox::currentIndexChanged), this, [this] {
        rebuildMethods();
        recompute();
    });
    connect(m_loadTemplate, &QPushButton::clicked, this, &FormationPickerPanel::loadTemplateDialog);
    for (QDoubleSpinBox *s : {m_minSpacing, m_maxSpeed, m_maxAcceleration})
        connect(s, qOverload<double>(&QDoubleSpinBox::valueChanged), this, [this] { recompute(); });
    connect(m_table, &QTableWidget::cellClicked, this, [this](int row, int) {
        if (QTableWidgetItem *item = m_table->item(row, ColMethod))
            setChosenMethod(item->text());
    });
    connect(m_execute, &QPushButton::clicked, this, &FormationPickerPanel::execute);
    connect(m_cancel, &QPushButton::clicked, this, &FormationPickerPanel::cancel);
    rebuildMethods();
    recompute();
}

void FormationPickerPanel::setRobots(const std::vector<ssl::ai::FormationRobot> &robots)
{
    const std::vector<int> keep = selectedRobots();
    m_robots = robots;
    rebuildRobotList();
    if (!keep.empty())
        setSelectedRobots(keep); // recomputes
    else
        recompute();
}

void FormationPickerPanel::rebuildRobotList()
{
    m_updating = true;
    m_robotList->clear();
    for (const auto &r : m_robots) {
        auto *item = new QListWidgetItem(QStringLiteral("robot %1  (%2, %3) m")
                                             .arg(r.id)
                                             .arg(r.position_m.x(), 0, 'f', 2)
                                             .arg(r.position_m.y(), 0, 'f', 2));
        item->setData(Qt::UserRole, r.id);
        item->setFlags(item->flags() | Qt::ItemIsUserCheckable);
        item->setCheckState(Qt::Checked);
        m_robotList->addItem(item);
    }
    m_updating = false;
}

void FormationPickerPanel::setSelectedRobots(const std::vector<int> &ids)
{
    m_updating = true;
    for (int i = 0; i < m_robotList->count(); ++i) {
        QListWidgetItem *item = m_robotList->item(i);
        const bool on = std::find(ids.begin(), ids.end(), item->data(Qt::UserRole).toInt()) != ids.end();
        item->setCheckState(on ? Qt::Checked : Qt::Unchecked);
    }
    m_updating = false;
    recompute();
}

std::vector<int> FormationPickerPanel::selectedRobots() const
{
    std::vector<int> ids;
    for (int i = 0; i < m_robotList->count(); ++i)
        if (m_robotList->item(i)->checkState() == Qt::Checked)
            ids.push_back(m_robotList->item(i)->data(Qt::UserRole).toInt());
    return ids;
}

void FormationPickerPanel::setShape(Shape shape) { m_shape->setCurrentIndex(static_cast<int>(shape)); }

FormationPickerPanel::Shape FormationPickerPanel::shape() const { return static_cast<Shape>(m_shape->currentIndex()); }

bool FormationPickerPanel::loadTemplate(const QString &path)
{
    const QString resolved = QFileInfo::exists(path) ? path : FormationTemplateFile::builtInPath(path);
    const FormationTemplateLoad load = FormationTemplateFile::load(resolved);
    if (!load.formation) {
        showStatus(load.error, true);
        return false;
    }
    m_templatePoints = load.formation->points;
    m_templateScaling = load.formation->scaling;
    m_templateName = load.formation->name;
    m_templateLabel->setText(QStringLiteral("%1 (%2 points%3)")
                                 .arg(m_templateName)
                                 .arg(m_templatePoints.size())
                                 .arg(m_templateScaling ? tr(", scalable") : QString()));
    if (shape() != Shape::Template)
        setShape(Shape::Template); // recomputes
    else
        recompute();
    return true;
}

void FormationPickerPanel::loadTemplateDialog()
{
    const QString path = QFileDialog::getOpenFileName(this, tr("Formation template"), {}, tr("Templates (*.json)"));
    if (!path.isEmpty())
        loadTemplate(path);
}

void FormationPickerPanel::setCustomPoints(const ai::Points2 &points_m)
{
    m_customPoints = points_m;
    if (shape() == Shape::Custom)
        recompute();
}

void FormationPickerPanel::setMinSpacing(double metres) { m_minSpacing->setValue(metres); }

QStringList FormationPickerPanel::methodNames() const
{
    QStringList names;
    if (shape() == Shape::Custom)
        names << kAsDrawn;
    for (const auto &m : FormationSolver::methods(solverShape(shape())))
        names << QString::fromStdString(m);
    return names;
}

void FormationPickerPanel::rebuildMethods()
{
    for (QCheckBox *c : m_methodChecks)
        delete c;
    m_methodChecks.clear();
    const QString chosen = m_chosen->currentText();
    m_chosen->clear();
    for (const QString &m : methodNames()) {
        auto *c = new QCheckBox(m);
        c->setChecked(true);
        connect(c, &QCheckBox::toggled, this, [this] { recompute(); });
        m_methodBox->layout()->addWidget(c);
        m_methodChecks.push_back(c);
        m_chosen->addItem(m);
    }
    const int keep = m_chosen->findText(chosen.isEmpty() ? QStringLiteral("optimal_spaced") : chosen);
    m_chosen->setCurrentIndex(keep >= 0 ? keep : m_chosen->findText(QStringLiteral("optimal_spaced")));
}

void FormationPickerPanel::setMethodChecked(const QString &method, bool checked)
{
    for (QCheckBox *c : m_methodChecks)
        if (c->text() == method)
            c->setChecked(checked);
}

void FormationPickerPanel::setChosenMethod(const QString &method)
{
    const int i = m_chosen->findText(method);
    if (i >= 0)
        m_chosen->setCurrentIndex(i);
}

QString FormationPickerPanel::chosenMethod() const { return m_chosen->currentText(); }

QString FormationPickerPanel::statusText() const { return m_status->text(); }

void FormationPickerPanel::showStatus(const QString &text, bool error)
{
    m_status->setText(text);
    m_status->setStyleSheet(error ? QStringLiteral("color: #b00020") : QString());
}

void FormationPickerPanel::recompute()
{
    m_previews.clear();
    m_table->setRowCount(0);
    FormationRequest request;
    request.shape = solverShape(shape());
    request.minSpacing = m_minSpacing->value();
    std::vector<int> ids;
    for (const int id : selectedRobots())
        for (const auto &r : m_robots)
            if (r.id == id) {
                ids.push_back(id);
                request.positions.push_back(r.position_m);
            }
    if (shape() == Shape::Template) {
        request.templatePoints = m_templatePoints;
        request.templateScaling = m_templateScaling;
    } else if (shape() == Shape::Custom) {
        request.templatePoints = m_customPoints;
        request.templateScaling = true;
    }
    m_limits.maxSpeed = m_maxSpeed->value();
    m_limits.maxAcceleration = m_maxAcceleration->value();
    // The planner keeps robots apart by up to its default margin, less than the targets' spacing.
    m_limits.margin =
        std::max(0.0, std::min(FormationTrajectoryPlanner::Limits{}.margin,
                               request.minSpacing - 2 * m_limits.robotRadius - kArrivalGap_m));
    const FormationTrajectoryPlanner planner(m_limits);

    QString problem;
    if (ids.empty())
        problem = tr("Select robots.");
    else if (shape() == Shape::Template && m_templatePoints.empty())
        problem = tr("Load a template file.");
    else if (shape() == Shape::Custom && m_customPoints.empty())
        problem = tr("Draw points on the field view.");
    for (QCheckBox *c : m_methodChecks) {
        if (!problem.isEmpty() || !c->isChecked())
            continue;
        const std::string method = c->text().toStdString();
        FormationPreview p;
        p.robotIds = ids;
        p.starts = request.positions;
        if (method == kAsDrawn) {
            const auto start = std::chrono::steady_clock::now();
            if (m_customPoints.size() < ids.size()) {
                p.result = FormationResult::failure(method, "fewer drawn points than robots");
            } else {
                Eigen::MatrixXd cost(static_cast<Eigen::Index>(ids.size()), static_cast<Eigen::Index>(m_customPoints.size()));
                for (size_t i = 0; i < ids.size(); ++i)
                    for (size_t k = 0; k < m_customPoints.size(); ++k)
                        cost(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(k)) =
                            (request.positions[i] - m_customPoints[k]).norm();
                const std::vector<int> slot = HungarianAssignment::solve(cost);
                Points2 targets;
                for (const int k : slot)
                    targets.push_back(m_customPoints[static_cast<size_t>(k)]);
                p.result = FormationResult::fromTargets(method, request.positions, targets);
                p.result.description = "the drawn points, optimal assignment";
            }
            p.result.time_us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count();
        } else {
            p.result = FormationSolver::solve(request, method);
        }
        if (p.result.ok()) {
            const FormationPlan plan = planner.plan(p.starts, p.result.targets);
            if (plan.collisionFree)
                p.timeToFormation = plan.timeToFormation;
            else
                p.planError = plan.error;
        }
        m_previews.push_back(p);
    }
    for (const auto &p : m_previews) {
        const int row = m_table->rowCount();
        m_table->insertRow(row);
        const auto cell = [&](int col, const QString &text) {
            auto *item = new QTableWidgetItem(text);
            if (col != ColMethod)
                item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
            m_table->setItem(row, col, item);
            return item;
        };
        cell(ColMethod, QString::fromStdString(p.result.method));
        if (!p.result.ok()) {
            cell(ColTotal, QString::fromStdString(p.result.error))->setTextAlignment(Qt::AlignLeft | Qt::AlignVCenter);
            m_table->setSpan(row, ColTotal, 1, ColCount - ColTotal);
            continue;
        }
        cell(ColTotal, QString::number(p.result.totalDisplacement, 'f', 3));
        cell(ColMax, QString::number(p.result.maxDisplacement, 'f', 3));
        cell(ColSpacing, QString::number(p.result.minSpacing, 'f', 3));
        cell(ColTime, QString::number(p.result.time_us / 1000.0, 'f', 2));
        QTableWidgetItem *t = cell(ColToFormation, p.timeToFormation >= 0 ? QString::number(p.timeToFormation, 'f', 2)
                                                                           : tr("no safe plan"));
        if (p.timeToFormation < 0)
            t->setToolTip(QString::fromStdString(p.planError));
    }
    if (problem.isEmpty())
        showStatus(tr("%1 robots, %2 methods compared.").arg(ids.size()).arg(m_previews.size()), false);
    else
        showStatus(problem, false);
    Q_EMIT previewsChanged(m_previews);
}

void FormationPickerPanel::execute()
{
    const std::string method = chosenMethod().toStdString();
    const FormationPreview *chosen = nullptr;
    for (const auto &p : m_previews)
        if (p.result.method == method)
            chosen = &p;
    if (!chosen || !chosen->result.ok()) {
        showStatus(tr("Nothing to execute: method %1 has no result.").arg(chosenMethod()), true);
        return;
    }
    const FormationPlan plan = FormationTrajectoryPlanner(m_limits).plan(chosen->starts, chosen->result.targets);
    if (!plan.collisionFree) {
        showStatus(tr("Not executed: %1").arg(QString::fromStdString(plan.error)), true);
        return;
    }
    FormationIntent intent;
    intent.robotIds = chosen->robotIds;
    intent.targets = chosen->result.targets;
    intent.method = method;
    static const char *const kShapes[] = {"line", "circle", "template", "custom"};
    intent.shape = kShapes[static_cast<int>(shape())];
    intent.trajectories = plan.trajectories;
    intent.timeToFormation = plan.timeToFormation;
    showStatus(tr("Executing %1: %2 robots, %3 s to formation.")
                   .arg(chosenMethod())
                   .arg(intent.robotIds.size())
                   .arg(plan.timeToFormation, 0, 'f', 2),
               false);
    Q_EMIT executeRequested(intent);
}

void FormationPickerPanel::cancel()
{
    showStatus(tr("Cancelled."), false);
    Q_EMIT cancelRequested();
}

} // namespace ssl::widgets
