#include "rockshed/io/cushion_sources.hpp"

#include "rockshed/core/error.hpp"
#include "rockshed/core/units.hpp"
#include "rockshed/io/data_table.hpp"

#include <fmt/format.h>

#include <filesystem>

namespace rockshed::io {

WaveSpeedSource read_wave_speed_regression(TableReader& table, const std::string& case_dir) {
    // [cushion] wave_speed = { data = "...", material = "sand", predictor = "Dr", value = 27.6,
    //                          allow_extrapolation = false }
    const std::string data = table.string("data");
    const std::string material = table.string("material");
    const std::string predictor_key = table.one_of("predictor");
    const double value = table.number("value");
    const bool allow_extrapolation = table.boolean_or("allow_extrapolation", false);
    table.finish();

    namespace fs = std::filesystem;
    const fs::path data_path =
        fs::path(data).is_absolute() ? fs::path(data) : fs::path(case_dir) / data;
    const DensityPredictor predictor = parse_density_predictor(predictor_key);

    // Errors inside the data file name the data file, its line and column; errors of
    // the case's choices point at the case key.
    const DataTable points_table = DataTable::read(data_path.lexically_normal().string());
    if (!has_material(points_table, material)) {
        std::string list;
        for (const auto& m : materials(points_table))
            list += (list.empty() ? "" : ", ") + fmt::format("\"{}\"", m);
        throw table.error("material", fmt::format("unknown material \"{}\" in {}; it has {}",
                                                  material, points_table.file(), list));
    }
    const WaveSpeedPoints points = select_points(points_table, material, predictor);
    core::LinearFit fit;
    try {
        fit = core::fit_line(points.density, points.wave_speed);
    } catch (const ParameterError& e) {
        throw table.error("material",
                          fmt::format("{}: material \"{}\", predictor {}: {}", points.file,
                                      points.material, predictor_key, e.what()));
    }
    core::LinePrediction p;
    try {
        p = core::predict(fit, value, allow_extrapolation);
    } catch (const ParameterError& e) {
        throw table.error(
            "value", fmt::format("{} ({} of {} in {}); set allow_extrapolation = true to use it",
                                 e.what(), predictor_key, points.material, points.file));
    }
    if (!(p.value > 0.0))
        throw table.error("value", fmt::format("the fitted Vσ at {} = {} % is {:.1f} m/s, not > 0",
                                               predictor_key, value, p.value));

    WaveSpeedSource src;
    src.kind = "regression";
    src.value = p.value;
    src.data_file = points.file;
    src.material = points.material;
    src.predictor = predictor_key;
    src.predictor_value = value;
    src.prediction_low = p.low;
    src.prediction_high = p.high;
    src.extrapolated = p.extrapolated;
    src.allow_extrapolation = allow_extrapolation;
    src.fit = std::move(fit);
    return src;
}

core::DesignInputs read_design_inputs(TableReader& codes) {
    // [codes]: every value in SI except the friction angle (degrees, as the manuals give it).
    core::DesignInputs in;
    in.lame_constant = codes.optional_number("lame_constant");
    in.plate_load_modulus = codes.optional_number("plate_load_modulus");
    if (auto phi = codes.optional_number("friction_angle"))
        in.friction_angle = units::deg_to_rad(*phi);
    in.unit_weight = codes.optional_number("unit_weight");
    in.contact_modulus = codes.optional_number("contact_modulus");
    in.block_radius = codes.optional_number("block_radius");
    in.block_mass = codes.optional_number("block_mass");

    const auto alpha = codes.optional_number("alpha");
    const auto form = codes.optional_one_of("alpha_form");
    if (alpha && form)
        throw codes.error("alpha_form", "give either alpha or alpha_form, not both");
    if (alpha) {
        in.alpha_rule = core::AlphaRule::Given;
        in.alpha = *alpha;
    } else if (form) {
        in.alpha_rule = *form == "D_over_T_pow_0.5" ? core::AlphaRule::SqrtDOverT
                                                    : core::AlphaRule::TOverDPower;
    }
    codes.finish();
    return in;
}

} // namespace rockshed::io
