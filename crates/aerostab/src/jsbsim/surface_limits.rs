//! Surface deflection limits from a JSBSim file's flight-control system: the bare-airframe
//! analysis does not run the FCS, but the FCS says how far each surface can move.
//!
//! For every FCS component of the aircraft file (`<flight_control>`, `<system>`,
//! `<autopilot>` written inline) whose output (its `<output>`, else its `name`) is a surface
//! position `fcs/<s>-pos-rad` or `fcs/<s>-pos-deg`:
//! - `<clipto>` with literal `<min>`/`<max>` limits the output directly (JSBSim
//!   FGFCSComponent::Clip);
//! - an `<aerosurface_scale>`'s `<range>` maps the normalised command onto [min, max], then
//!   multiplies by its `<gain>` (JSBSim FGDeadBand/FGAerosurfaceScale: output = range · gain).
//!
//! The tightest interval found for a surface is kept; degrees are converted to radians.
//! Limits given by properties instead of numbers are not read (the surface then keeps the
//! default of [`super::flight`]).

use super::properties::{canonical_input, Form};
use std::collections::HashMap;

/// Limits (rad) by canonical surface name (`fcs/<s>-pos-rad`) from the XML `text`.
/// Malformed XML gives an empty map (the model reader reports XML errors itself).
pub fn surface_limits(text: &str) -> HashMap<String, (f64, f64)> {
    let mut out: HashMap<String, (f64, f64)> = HashMap::new();
    let Ok(doc) = roxmltree::Document::parse(text) else {
        return out;
    };
    let number = |n: Option<roxmltree::Node>| -> Option<f64> {
        n.and_then(|n| n.text())
            .and_then(|t| t.trim().parse::<f64>().ok())
    };
    fn child<'a, 'i>(n: roxmltree::Node<'a, 'i>, tag: &str) -> Option<roxmltree::Node<'a, 'i>> {
        n.children()
            .find(|c| c.is_element() && c.tag_name().name() == tag)
    }
    for section in doc.root_element().children().filter(|c| {
        c.is_element()
            && matches!(
                c.tag_name().name(),
                "flight_control" | "system" | "autopilot"
            )
    }) {
        for comp in section.descendants().filter(|d| d.is_element()) {
            let output = child(comp, "output")
                .and_then(|o| o.text())
                .map(|t| t.trim().to_string())
                .or_else(|| comp.attribute("name").map(|n| n.trim().to_string()));
            let Some(output) = output else { continue };
            if !(output.ends_with("-pos-rad") || output.ends_with("-pos-deg"))
                || output.contains("/mag-")
            {
                continue;
            }
            let (canon, form) = canonical_input(&output);
            let to_rad = if form == Form::Deg {
                std::f64::consts::PI / 180.0
            } else {
                1.0
            };
            let mut found: Option<(f64, f64)> = None;
            if let Some(c) = child(comp, "clipto") {
                if let (Some(lo), Some(hi)) = (number(child(c, "min")), number(child(c, "max"))) {
                    found = Some((lo, hi));
                }
            }
            if found.is_none() && comp.tag_name().name() == "aerosurface_scale" {
                if let Some(r) = child(comp, "range") {
                    if let (Some(lo), Some(hi)) = (number(child(r, "min")), number(child(r, "max")))
                    {
                        let g = number(child(comp, "gain")).unwrap_or(1.0);
                        let (a, b) = (lo * g, hi * g);
                        found = Some((a.min(b), a.max(b)));
                    }
                }
            }
            if let Some((lo, hi)) = found {
                let (lo, hi) = (lo * to_rad, hi * to_rad);
                if !(lo.is_finite() && hi.is_finite() && lo < hi) {
                    continue;
                }
                let e = out.entry(canon).or_insert((lo, hi));
                *e = (e.0.max(lo), e.1.min(hi));
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn clipto_and_scaled_range() {
        let xml = r#"<fdm_config><flight_control>
            <channel name="p">
              <aerosurface_scale name="fcs/elevator-control"><input>x</input>
                <range><min>-28</min><max>23</max></range><gain>0.01745</gain></aerosurface_scale>
              <actuator name="fcs/elevator-actuator"><input>fcs/elevator-control</input>
                <clipto><min> -0.34 </min><max> 0.34 </max></clipto>
                <output>fcs/elevator-pos-rad</output></actuator>
              <aerosurface_scale name="fcs/rudder-control"><input>y</input>
                <range><min>-16</min><max>16</max></range><gain>0.01745</gain>
                <output>fcs/rudder-pos-rad</output></aerosurface_scale>
              <aerosurface_scale name="fcs/flap-pos-deg"><input>z</input>
                <range><min>0</min><max>30</max></range></aerosurface_scale>
            </channel></flight_control></fdm_config>"#;
        let l = surface_limits(xml);
        assert_eq!(l["fcs/elevator-pos-rad"], (-0.34, 0.34));
        let r = l["fcs/rudder-pos-rad"];
        assert!((r.0 + 16.0 * 0.01745).abs() < 1e-12 && (r.1 - 16.0 * 0.01745).abs() < 1e-12);
        let f = l["fcs/flap-pos-rad"];
        assert!((f.1 - 30f64.to_radians()).abs() < 1e-12);
    }
}
