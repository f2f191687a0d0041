#include "rockshed/studies/posture_warnings.hpp"

#include "rockshed/core/error.hpp"

#include <algorithm>

namespace rockshed::studies {

std::vector<std::string> other_posture_warnings(const core::PostureEnvelope& envelope) {
    std::vector<std::string> out;
    const core::PostureOutcome& g = envelope.governing_posture();
    const std::vector<std::string> none;
    for (std::size_t i = 0; i < envelope.postures.size(); ++i) {
        if (i == envelope.governing)
            continue;
        const core::PostureOutcome& o = envelope.postures[i];
        const std::string where = "posture " + std::string(core::posture_entry(o.posture).keyword) +
                                  " (" + std::string(core::shape_entry(o.shape.kind).keyword) +
                                  ", D = " + message_number(o.shape.diameter, 4) +
                                  " m), not governing, ";
        // A text the governing posture's same model gives word for word is reported already.
        const auto add = [&](const char* model, const std::vector<std::string>& warnings,
                             const std::vector<std::string>& governing) {
            for (const std::string& w : warnings)
                if (std::find(governing.begin(), governing.end(), w) == governing.end())
                    out.push_back(where + model + ": " + w);
        };
        add("the first wave", o.first_wave.warnings, g.first_wave.warnings);
        if (o.slab)
            add("the transmitted-force model", o.slab->warnings, g.slab ? g.slab->warnings : none);
        if (o.finite)
            add("the finite cushion", o.finite->warnings, g.finite ? g.finite->warnings : none);
    }
    return out;
}

} // namespace rockshed::studies
