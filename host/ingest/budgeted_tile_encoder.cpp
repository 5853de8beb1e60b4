#include "ingest/budgeted_tile_encoder.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "glidepath/crc32.hpp"
#include "glidepath/little_endian.hpp"
#include "glidepath/tile_format.hpp"
#include "ingest/plane_coder.hpp"
#include "ingest/tile_encoder.hpp"

namespace glidepath {

namespace {

using tile::sample_index;

// The full tile averaged over s x s groups of cells: levels are the group's
// fewest (a cell is wet only where all its full cells are), values the
// group's mean. Returns the coarse grid and its values [t][z][cell][c].
TileContent coarsen_into(const TileContent& full, int s, std::vector<double>& values) {
    TileContent coarse;
    coarse.nx = static_cast<std::uint32_t>((full.nx + s - 1) / s);
    coarse.ny = static_cast<std::uint32_t>((full.ny + s - 1) / s);
    coarse.spacing_m = full.spacing_m * s;
    coarse.origin_x_m = full.origin_x_m + 0.5 * (s - 1) * full.spacing_m;
    coarse.origin_y_m = full.origin_y_m + 0.5 * (s - 1) * full.spacing_m;
    coarse.projection_lat0_deg = full.projection_lat0_deg;
    coarse.projection_lon0_deg = full.projection_lon0_deg;
    coarse.ellipsoid_a_m = full.ellipsoid_a_m;
    coarse.ellipsoid_inv_f = full.ellipsoid_inv_f;
    coarse.projection_k0 = full.projection_k0;
    coarse.velocity_step_m_s = full.velocity_step_m_s;
    coarse.created_utc_s = full.created_utc_s;
    coarse.source_label = full.source_label;
    coarse.times_utc_s = full.times_utc_s;
    coarse.depths_m = full.depths_m;
    const std::size_t nz = full.nz(), nt = full.nt(), cells = static_cast<std::size_t>(coarse.nx) * coarse.ny;
    coarse.valid_levels.assign(cells, 0);
    for (std::size_t cy = 0; cy < coarse.ny; ++cy) {
        for (std::size_t cx = 0; cx < coarse.nx; ++cx) {
            std::uint8_t fewest = 255;
            for (std::size_t y = cy * s; y < std::min<std::size_t>(full.ny, (cy + 1) * s); ++y) {
                for (std::size_t x = cx * s; x < std::min<std::size_t>(full.nx, (cx + 1) * s); ++x) {
                    fewest = std::min(fewest, full.valid_levels[y * full.nx + x]);
                }
            }
            coarse.valid_levels[cy * coarse.nx + cx] = fewest;
        }
    }
    values.assign(nt * nz * cells * 2, 0.0);
    for (std::size_t t = 0; t < nt; ++t) {
        for (std::size_t z = 0; z < nz; ++z) {
            for (std::size_t cy = 0; cy < coarse.ny; ++cy) {
                for (std::size_t cx = 0; cx < coarse.nx; ++cx) {
                    const std::size_t cell = cy * coarse.nx + cx;
                    if (coarse.valid_levels[cell] <= z) continue;
                    double sum[2] = {0.0, 0.0};
                    int count = 0;
                    for (std::size_t y = cy * s; y < std::min<std::size_t>(full.ny, (cy + 1) * s); ++y) {
                        for (std::size_t x = cx * s; x < std::min<std::size_t>(full.nx, (cx + 1) * s); ++x) {
                            for (std::size_t c = 0; c < 2; ++c) sum[c] += full.samples[sample_index(t, z, y, x, c, full.nx, full.ny, nz)];
                            ++count;
                        }
                    }
                    for (std::size_t c = 0; c < 2; ++c) {
                        values[((t * nz + z) * cells + cell) * 2 + c] = sum[c] / count * full.velocity_step_m_s;
                    }
                }
            }
        }
    }
    return coarse;
}

// The leading `modes` eigenvectors of the profiles' second-moment matrix
// over the deepest columns, each scaled to a largest |value| of 1 and a
// non-negative surface value; levels below the deepest column repeat its
// last value. Rounded to float, as the file stores them.
std::vector<float> depth_modes(const TileContent& coarse, const std::vector<double>& values, int& modes) {
    const std::size_t nz = coarse.nz(), nt = coarse.nt(), cells = coarse.valid_levels.size();
    const std::size_t deepest = *std::max_element(coarse.valid_levels.begin(), coarse.valid_levels.end());
    if (deepest == 0) throw std::invalid_argument("budgeted tile: no wet cell");
    modes = std::min<int>(modes, static_cast<int>(deepest));
    Eigen::MatrixXd moment = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(deepest), static_cast<Eigen::Index>(deepest));
    Eigen::VectorXd column(static_cast<Eigen::Index>(deepest));
    for (std::size_t cell = 0; cell < cells; ++cell) {
        if (coarse.valid_levels[cell] != deepest) continue;
        for (std::size_t t = 0; t < nt; ++t) {
            for (std::size_t c = 0; c < 2; ++c) {
                for (std::size_t z = 0; z < deepest; ++z) column[static_cast<Eigen::Index>(z)] = values[((t * nz + z) * cells + cell) * 2 + c];
                moment.noalias() += column * column.transpose();
            }
        }
    }
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(moment);
    std::vector<float> z_modes(nz * static_cast<std::size_t>(modes), 0.0f);
    for (int m = 0; m < modes; ++m) {
        Eigen::VectorXd v = solver.eigenvectors().col(static_cast<Eigen::Index>(deepest) - 1 - m);  // ascending order
        const double largest = v.cwiseAbs().maxCoeff();
        if (largest > 0.0) v /= largest;
        if (v[0] < 0.0) v = -v;
        for (std::size_t z = 0; z < nz; ++z) {
            z_modes[z * modes + m] = static_cast<float>(v[static_cast<Eigen::Index>(std::min(z, deepest - 1))]);
        }
    }
    return z_modes;
}

// Value of term k at t (g_0 = 1, then cos and sin of each frequency).
double term_value(const std::vector<double>& frequencies, std::size_t k, double t_utc_s) {
    if (k == 0) return 1.0;
    const double phase = frequencies[(k - 1) / 2] * t_utc_s;
    return (k % 2 == 1) ? std::cos(phase) : std::sin(phase);
}

}  // namespace

CoarseGrid coarsen(const TileContent& full, int factor) {
    if (factor < 1 || factor > 64) throw std::invalid_argument("budgeted tile: cell averaging factor out of range");
    CoarseGrid g;
    g.factor = factor;
    g.grid = coarsen_into(full, factor, g.values);
    return g;
}

std::string BudgetedRepresentation::describe() const {
    char text[160];
    std::snprintf(text, sizeof text, "%dx cells, %d depth mode%s, %lld h knots%s, coefficient step %.4f m/s", spatial_factor,
                  mode_count, mode_count == 1 ? "" : "s", static_cast<long long>(knot_spacing_s / 3600),
                  harmonics == 0 ? "" : harmonics == 1 ? " x semidiurnal harmonic" : " x semidiurnal and diurnal harmonics",
                  coefficient_step_m_s);
    return text;
}

BudgetedFit fit_budgeted(const TileContent& full, const BudgetedRepresentation& representation,
                         const std::vector<float>* fixed_modes) {
    return fit_budgeted(coarsen(full, representation.spatial_factor), representation, fixed_modes);
}

BudgetedFit fit_budgeted(const CoarseGrid& grid, const BudgetedRepresentation& representation,
                         const std::vector<float>* fixed_modes) {
    const BudgetedRepresentation& r = representation;
    const TileContent& full = grid.grid;  // its times and depths are the full tile's
    if (r.spatial_factor < 1 || r.spatial_factor > 64 || r.mode_count < 1 || r.harmonics < 0 || r.harmonics > 2 || r.knot_spacing_s < 60 || r.block_cells < 1 ||
        r.block_cells > tile::kMaxBlockCells) {
        throw std::invalid_argument("budgeted tile: representation out of range (" + r.describe() + ")");
    }
    if (grid.factor != r.spatial_factor) throw std::invalid_argument("budgeted tile: the averaged grid is not the representation's");
    BudgetedFit fit;
    fit.representation = r;
    const std::vector<double>& values = grid.values;
    fit.coarse = grid.grid;
    fit.coarse.block_cells = static_cast<std::uint16_t>(r.block_cells);
    int modes = std::min<int>(r.mode_count, static_cast<int>(full.nz()));
    if (fixed_modes != nullptr) {
        if (fixed_modes->size() != full.nz() * static_cast<std::size_t>(modes)) {
            throw std::invalid_argument("budgeted tile: the fixed depth modes do not match the levels");
        }
        fit.modes = *fixed_modes;
    } else {
        fit.modes = depth_modes(fit.coarse, values, modes);
    }
    fit.representation.mode_count = modes;
    if (r.harmonics >= 1) fit.frequencies_rad_s.push_back(kSemidiurnalRadPerS);
    if (r.harmonics >= 2) fit.frequencies_rad_s.push_back(kDiurnalRadPerS);

    // Knots at UTC multiples of the spacing, covering the times.
    const std::int64_t spacing = r.knot_spacing_s;
    const auto floor_div = [](std::int64_t a, std::int64_t b) { return a / b - ((a % b != 0) && ((a < 0) != (b < 0))); };
    const std::int64_t first = floor_div(full.times_utc_s.front(), spacing) * spacing;
    std::int64_t last = -floor_div(-full.times_utc_s.back(), spacing) * spacing;
    if (last == first) last = first + spacing;
    for (std::int64_t k = first; k <= last; k += spacing) fit.knots_utc_s.push_back(k);
    if (fit.knots_utc_s.size() > tile::kMaxKnots) throw std::invalid_argument("budgeted tile: too many knots for " + r.describe());

    // The time basis B [t][knot * terms + term] and its least-squares
    // projector P = (B'B + small ridge)^-1 B'.
    const std::size_t nt = full.nt(), nz = full.nz(), knots = fit.knots_utc_s.size(), terms = fit.terms();
    const auto columns = static_cast<Eigen::Index>(knots * terms);
    Eigen::MatrixXd basis = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(nt), columns);
    for (std::size_t t = 0; t < nt; ++t) {
        const double time = static_cast<double>(full.times_utc_s[t]);
        std::size_t j = 0;
        while (j + 2 < knots && static_cast<double>(fit.knots_utc_s[j + 1]) <= time) ++j;
        const double h0 = (static_cast<double>(fit.knots_utc_s[j + 1]) - time) / static_cast<double>(spacing);
        for (std::size_t k = 0; k < terms; ++k) {
            const double g = term_value(fit.frequencies_rad_s, k, time);
            basis(static_cast<Eigen::Index>(t), static_cast<Eigen::Index>(j * terms + k)) = h0 * g;
            basis(static_cast<Eigen::Index>(t), static_cast<Eigen::Index>((j + 1) * terms + k)) = (1.0 - h0) * g;
        }
    }
    Eigen::MatrixXd normal = basis.transpose() * basis;
    const double ridge = 1e-8 * std::max(1.0, normal.trace() / static_cast<double>(columns));
    normal.diagonal().array() += ridge;
    const Eigen::MatrixXd projector = normal.ldlt().solve(basis.transpose());  // columns x nt

    // Per cell and component: the column on the modes at each time (least
    // squares over its wet levels), then each mode's series on the basis.
    const std::size_t cells = fit.coarse.valid_levels.size();
    const auto mode_index = static_cast<std::size_t>(modes);
    fit.coefficients.assign(cells * knots * terms * mode_index * 2, 0.0);
    std::vector<Eigen::MatrixXd> column_projectors(nz + 1);
    for (std::size_t levels = 1; levels <= nz; ++levels) {
        const std::size_t used = std::min(levels, mode_index);
        Eigen::MatrixXd a(static_cast<Eigen::Index>(levels), static_cast<Eigen::Index>(used));
        for (std::size_t z = 0; z < levels; ++z) {
            for (std::size_t m = 0; m < used; ++m) a(static_cast<Eigen::Index>(z), static_cast<Eigen::Index>(m)) = fit.modes[z * mode_index + m];
        }
        column_projectors[levels] = (a.transpose() * a).ldlt().solve(a.transpose());
    }
    Eigen::MatrixXd series(static_cast<Eigen::Index>(nt), static_cast<Eigen::Index>(mode_index));
    for (std::size_t cell = 0; cell < cells; ++cell) {
        const std::size_t levels = fit.coarse.valid_levels[cell];
        if (levels == 0) continue;
        const std::size_t used = std::min(levels, mode_index);
        const Eigen::MatrixXd& to_modes = column_projectors[levels];
        for (std::size_t c = 0; c < 2; ++c) {
            Eigen::VectorXd column(static_cast<Eigen::Index>(levels));
            for (std::size_t t = 0; t < nt; ++t) {
                for (std::size_t z = 0; z < levels; ++z) column[static_cast<Eigen::Index>(z)] = values[((t * nz + z) * cells + cell) * 2 + c];
                series.row(static_cast<Eigen::Index>(t)).head(static_cast<Eigen::Index>(used)) = (to_modes * column).transpose();
            }
            const Eigen::MatrixXd on_basis = projector * series.leftCols(static_cast<Eigen::Index>(used));  // columns x used
            for (std::size_t j = 0; j < knots; ++j) {
                for (std::size_t k = 0; k < terms; ++k) {
                    for (std::size_t m = 0; m < used; ++m) {
                        fit.coefficients[(((cell * knots + j) * terms + k) * mode_index + m) * 2 + c] =
                            on_basis(static_cast<Eigen::Index>(j * terms + k), static_cast<Eigen::Index>(m));
                    }
                }
            }
        }
    }
    return fit;
}

std::vector<std::uint8_t> encode_budgeted(const BudgetedFit& fit, double step_m_s, double max_error_m_s, double rms_error_m_s,
                                          const std::vector<int>* chunk_shifts) {
    const TileContent& c = fit.coarse;
    const std::size_t knots = fit.knots_utc_s.size(), terms = fit.terms();
    const auto modes = static_cast<std::size_t>(fit.representation.mode_count);
    if (!(step_m_s > 0.0)) throw std::invalid_argument("budgeted tile: coefficient step must be positive");
    for (const double coefficient : fit.coefficients) {
        if (!(std::fabs(std::nearbyint(coefficient / step_m_s)) <= tile::kMaxAbsSample)) {
            throw std::invalid_argument("budgeted tile: a coefficient exceeds the int16 range at this step");
        }
    }
    const std::uint32_t blocks_x = (c.nx + c.block_cells - 1u) / c.block_cells;
    const std::uint32_t blocks_y = (c.ny + c.block_cells - 1u) / c.block_cells;
    std::vector<std::vector<std::uint8_t>> chunks;
    for (std::uint32_t by = 0; by < blocks_y; ++by) {
        for (std::uint32_t bx = 0; bx < blocks_x; ++bx) {
            const PlaneBounds b{bx * std::size_t{c.block_cells}, std::min<std::size_t>(c.nx, (bx + 1u) * std::size_t{c.block_cells}),
                                by * std::size_t{c.block_cells}, std::min<std::size_t>(c.ny, (by + 1u) * std::size_t{c.block_cells})};
            std::uint8_t deepest = 0;
            for (std::size_t y = b.y0; y < b.y1; ++y) {
                for (std::size_t x = b.x0; x < b.x1; ++x) deepest = std::max(deepest, c.valid_levels[y * c.nx + x]);
            }
            for (std::size_t j = 0; j < knots; ++j) {
                const int shift = chunk_shifts != nullptr ? chunk_shifts->at(chunks.size()) : 0;
                if (shift < 0 || shift >= (1 << tile::kStepShiftBits)) throw std::invalid_argument("budgeted tile: chunk step shift out of range");
                const double chunk_step_m_s = step_m_s * static_cast<double>(1 << shift);
                BitWriter writer;
                writer.write_bits(static_cast<std::uint32_t>(shift), tile::kStepShiftBits);
                for (std::size_t k = 0; k < terms; ++k) {
                    for (std::size_t m = 0; m < modes && m < deepest; ++m) {
                        for (std::size_t comp = 0; comp < 2; ++comp) {
                            const auto valid = [&](std::size_t x, std::size_t y) { return c.valid_levels[y * c.nx + x] > m; };
                            const auto field = [&](std::size_t x, std::size_t y) {
                                const double coefficient = fit.coefficients[((((y * c.nx + x) * knots + j) * terms + k) * modes + m) * 2 + comp];
                                return static_cast<std::int32_t>(std::nearbyint(coefficient / chunk_step_m_s));
                            };
                            bool all_zero = true;
                            for (std::size_t y = b.y0; y < b.y1 && all_zero; ++y) {
                                for (std::size_t x = b.x0; x < b.x1 && all_zero; ++x) all_zero = !valid(x, y) || field(x, y) == 0;
                            }
                            if (all_zero) {
                                writer.write_bit(1);  // a plane of zeros: nothing more
                                continue;
                            }
                            write_plane(writer, false, plane_residual_codes(b, valid, field, false),
                                        plane_residual_codes(b, valid, field, true));
                        }
                    }
                }
                chunks.push_back(writer.bytes());
            }
        }
    }

    const std::vector<std::uint8_t> axes = tile_axes_section(c);
    const std::vector<std::uint8_t> levels = tile_levels_section(c.valid_levels);
    std::vector<std::uint8_t> basis(knots * 8 + fit.frequencies_rad_s.size() * 8 + fit.modes.size() * 4);
    std::uint8_t* at = basis.data();
    for (std::int64_t knot : fit.knots_utc_s) {
        le::store_i64(at, knot);
        at += 8;
    }
    for (double w : fit.frequencies_rad_s) {
        le::store_f64(at, w);
        at += 8;
    }
    for (float z : fit.modes) {
        le::store_f32(at, z);
        at += 4;
    }

    const std::size_t axes_offset = tile::kHeaderSizeBytes;
    const std::size_t levels_offset = axes_offset + axes.size();
    const std::size_t basis_offset = levels_offset + levels.size();
    const std::size_t directory_offset = basis_offset + basis.size();
    const std::size_t directory_size = chunks.size() * tile::kDirectoryEntryBytes;
    std::size_t total = directory_offset + directory_size;
    for (const auto& chunk : chunks) total += chunk.size();
    if (total > UINT32_MAX) throw std::invalid_argument("budgeted tile: encoded file exceeds 4 GiB");

    std::vector<std::uint8_t> file(total, 0);
    std::uint8_t* h = file.data();
    TileContent header_content = c;
    header_content.max_quantisation_error_m_s = max_error_m_s;
    header_content.rms_quantisation_error_m_s = rms_error_m_s;
    write_common_header(h, header_content, tile::kBudgetedFormatVersion);
    const auto section = [&](std::size_t offset_field, std::size_t offset, const std::vector<std::uint8_t>& bytes) {
        le::store_u32(h + offset_field, static_cast<std::uint32_t>(offset));
        le::store_u32(h + offset_field + 4, static_cast<std::uint32_t>(bytes.size()));
        le::store_u32(h + offset_field + 8, crc32(bytes.data(), bytes.size()));
        std::copy(bytes.begin(), bytes.end(), file.begin() + static_cast<std::ptrdiff_t>(offset));
    };
    section(tile::offset::axes_offset, axes_offset, axes);
    section(tile::offset::levels_offset, levels_offset, levels);
    section(tile::offset::basis_offset, basis_offset, basis);
    le::store_u16(h + tile::offset::knot_count, static_cast<std::uint16_t>(knots));
    h[tile::offset::mode_count] = static_cast<std::uint8_t>(modes);
    h[tile::offset::frequency_count] = static_cast<std::uint8_t>(fit.frequencies_rad_s.size());
    le::store_f64(h + tile::offset::coefficient_step_m_s, step_m_s);
    h[tile::offset::spatial_factor] = static_cast<std::uint8_t>(fit.representation.spatial_factor);
    std::size_t chunk_offset = directory_offset + directory_size;
    for (std::size_t i = 0; i < chunks.size(); ++i) {
        std::uint8_t* entry = h + directory_offset + i * tile::kDirectoryEntryBytes;
        le::store_u32(entry, static_cast<std::uint32_t>(chunk_offset));
        le::store_u32(entry + 4, static_cast<std::uint32_t>(chunks[i].size()));
        le::store_u32(entry + 8, crc32(chunks[i].data(), chunks[i].size()));
        std::copy(chunks[i].begin(), chunks[i].end(), file.begin() + static_cast<std::ptrdiff_t>(chunk_offset));
        chunk_offset += chunks[i].size();
    }
    le::store_u32(h + tile::offset::directory_offset, static_cast<std::uint32_t>(directory_offset));
    le::store_u32(h + tile::offset::directory_size, static_cast<std::uint32_t>(directory_size));
    le::store_u32(h + tile::offset::directory_crc, crc32(h + directory_offset, directory_size));
    le::store_u32(h + tile::offset::file_size, static_cast<std::uint32_t>(total));
    le::store_u32(h + tile::offset::header_crc, crc32(h, tile::kHeaderCrcOffset));
    return file;
}

void record_budgeted_errors(std::vector<std::uint8_t>& file, double max_error_m_s, double rms_error_m_s) {
    if (file.size() < tile::kHeaderSizeBytes) throw std::invalid_argument("budgeted tile: file shorter than its header");
    le::store_f64(file.data() + tile::offset::max_quantisation_error_m_s, max_error_m_s);
    le::store_f64(file.data() + tile::offset::rms_quantisation_error_m_s, rms_error_m_s);
    le::store_u32(file.data() + tile::offset::header_crc, crc32(file.data(), tile::kHeaderCrcOffset));
}

}  // namespace glidepath
