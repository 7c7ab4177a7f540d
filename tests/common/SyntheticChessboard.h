#pragma once
// Test helper: photos of a chessboard taken by a known pinhole camera with
// OpenCV's lens distortion, rendered independently of the code under test.
// Each output pixel is 3 × 3 sub-samples; each sub-sample's distorted pixel
// is undistorted by cv::undistortPoints (iterated to 1e-14, once per camera:
// undistortion does not depend on the pose), turned into a point on the board
// plane through the inverse of the plane's homography H = [r1 r2 t], and
// coloured by the checker it falls in. The average is the pixel (area
// anti-aliasing), plus a little seeded noise.
#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>

#include <cmath>
#include <vector>

namespace ssl::testing {

class SyntheticChessboard
{
public:
    // board: inner corners (cols × rows); the board has (cols+1) × (rows+1)
    // squares, a white border one square wide and grey beyond.
    SyntheticChessboard(cv::Size imageSize, cv::Matx33d K, cv::Vec<double, 5> distortion, cv::Size board, double square_m)
        : m_size(imageSize), m_K(K), m_D(distortion), m_board(board), m_square(square_m)
    {
        constexpr int n = kSub;
        std::vector<cv::Point2d> distorted;
        distorted.reserve(std::size_t(m_size.area() * n * n));
        for (int y = 0; y < m_size.height; ++y)
            for (int x = 0; x < m_size.width; ++x)
                for (int j = 0; j < n; ++j)
                    for (int i = 0; i < n; ++i)
                        distorted.emplace_back(x - 0.5 + (i + 0.5) / n, y - 0.5 + (j + 0.5) / n);
        cv::undistortPoints(distorted, m_normalized, cv::Mat(m_K), cv::Mat(m_D), cv::noArray(), cv::noArray(),
                            cv::TermCriteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 30, 1e-10));
    }

    // Board pose: tilted by (ax, ay, az) degrees about the camera's x, y, z
    // axes, its centre at `centre_m` in the camera frame.
    static void pose(double ax_deg, double ay_deg, double az_deg, cv::Vec3d centre_m, cv::Size board, double square_m,
                     cv::Vec3d &rvec, cv::Vec3d &tvec)
    {
        const double d = M_PI / 180.0;
        cv::Matx33d Rx, Ry, Rz;
        cv::Rodrigues(cv::Vec3d(ax_deg * d, 0, 0), Rx);
        cv::Rodrigues(cv::Vec3d(0, ay_deg * d, 0), Ry);
        cv::Rodrigues(cv::Vec3d(0, 0, az_deg * d), Rz);
        const cv::Matx33d R = Rx * Ry * Rz;
        cv::Rodrigues(R, rvec);
        const cv::Vec3d mid(0.5 * (board.width - 1) * square_m, 0.5 * (board.height - 1) * square_m, 0.0);
        tvec = centre_m - R * mid;
    }

    cv::Mat render(const cv::Vec3d &rvec, const cv::Vec3d &tvec, unsigned noiseSeed = 1) const
    {
        cv::Matx33d R;
        cv::Rodrigues(rvec, R);
        const cv::Matx33d H(R(0, 0), R(0, 1), tvec[0], R(1, 0), R(1, 1), tvec[1], R(2, 0), R(2, 1), tvec[2]);
        const cv::Matx33d Hinv = H.inv();
        cv::Mat img(m_size, CV_32F);
        constexpr int n = kSub;
        std::size_t k = 0;
        for (int y = 0; y < m_size.height; ++y) {
            float *row = img.ptr<float>(y);
            for (int x = 0; x < m_size.width; ++x) {
                double sum = 0.0;
                for (int s = 0; s < n * n; ++s, ++k) {
                    const cv::Point2d &p = m_normalized[k];
                    const cv::Vec3d b = Hinv * cv::Vec3d(p.x, p.y, 1.0);
                    sum += b[2] > 0.0 || b[2] < 0.0 ? shade(b[0] / b[2], b[1] / b[2]) : kGrey;
                }
                row[x] = float(sum / (n * n));
            }
        }
        cv::Mat noise(m_size, CV_32F);
        cv::RNG rng(noiseSeed);
        rng.fill(noise, cv::RNG::NORMAL, 0.0, 2.0);
        img += noise;
        cv::Mat out;
        img.convertTo(out, CV_8U);
        return out;
    }

    // Where the inner corners land (cv::projectPoints), row by row.
    std::vector<cv::Point2d> corners(const cv::Vec3d &rvec, const cv::Vec3d &tvec) const
    {
        std::vector<cv::Point3d> obj;
        for (int r = 0; r < m_board.height; ++r)
            for (int c = 0; c < m_board.width; ++c)
                obj.emplace_back(c * m_square, r * m_square, 0.0);
        std::vector<cv::Point2d> px;
        cv::projectPoints(obj, rvec, tvec, cv::Mat(m_K), cv::Mat(m_D), px);
        return px;
    }

private:
    static constexpr int kSub = 3;
    static constexpr double kBlack = 30.0, kWhite = 220.0, kGrey = 110.0;

    double shade(double u, double v) const
    {
        const double s = m_square;
        const double u0 = -s, v0 = -s, u1 = m_board.width * s, v1 = m_board.height * s; // checker area
        if (u >= u0 && u < u1 && v >= v0 && v < v1) {
            const long i = long(std::floor(u / s)) + long(std::floor(v / s));
            return (i % 2 == 0) ? kWhite : kBlack;
        }
        if (u >= u0 - s && u < u1 + s && v >= v0 - s && v < v1 + s)
            return kWhite;
        return kGrey;
    }

    cv::Size m_size;
    cv::Matx33d m_K;
    cv::Vec<double, 5> m_D;
    cv::Size m_board;
    double m_square;
    std::vector<cv::Point2d> m_normalized;
};

} // namespace ssl::testing
