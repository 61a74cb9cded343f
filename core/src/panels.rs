//! The one list of panels that the Figure 1 view, the exported figure and the sphere row all
//! show, in order: Deshmukh & Green 2020's Figure 1 (a)–(e), then the other shipped techniques
//! as (f), (g), … when asked for, then the user's own techniques.

use crate::renderer::Renderer;
use crate::technique::Technique;

/// The panels in order, as whatever names a technique (a [`crate::TechniqueRef`], or the
/// window's ids): (a)–(e), the extras when `extras`, then `users`.
pub fn panels<T: From<Technique>>(extras: bool, users: impl IntoIterator<Item = T>) -> Vec<T> {
    let extra = Technique::extras().filter(|_| extras);
    Technique::FIGURE_1
        .into_iter()
        .chain(extra)
        .map(T::from)
        .chain(users)
        .collect()
}

/// The panels a renderer profile shows, in the same order: under a renderer, the built-ins it
/// does not ship are left out (every command's figure, row and "all" list, and the window's
/// exported figure). With `extras`, every technique the profile shows.
pub fn panels_under<T: From<Technique>>(
    renderer: Renderer,
    extras: bool,
    users: impl IntoIterator<Item = T>,
) -> Vec<T> {
    let extra = Technique::extras().filter(|_| extras);
    Technique::FIGURE_1
        .into_iter()
        .chain(extra)
        .filter(|&t| renderer.shows(t))
        .map(T::from)
        .chain(users)
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::TechniqueRef;

    #[test]
    fn figure_then_extras_then_users() {
        let ids = |v: Vec<TechniqueRef>| v.iter().map(|t| t.id().to_owned()).collect::<Vec<_>>();
        assert_eq!(
            ids(panels(false, None)),
            ["none", "harsh", "estevez", "chiang", "dreamworks"]
        );
        let all = panels::<TechniqueRef>(true, None);
        assert_eq!(all.len(), Technique::ALL.len());
        let letters: String = all
            .iter()
            .filter_map(TechniqueRef::builtin)
            .map(Technique::figure_letter)
            .collect();
        // One letter each, in order from (a).
        let want: String = (b'a'..)
            .take(Technique::ALL.len())
            .map(char::from)
            .collect();
        assert_eq!(letters, want);
        let u =
            crate::UserRef::new(crate::UserTechnique::new("mine", "ng_wi", vec![], "").unwrap());
        let with_user = panels(false, [TechniqueRef::from(u)]);
        assert_eq!(ids(with_user).last().map(String::as_str), Some("mine"));
    }

    #[test]
    fn a_renderer_shows_what_it_ships_in_panel_order() {
        for r in Renderer::ALL {
            let all = panels_under::<Technique>(r, true, None);
            let want: Vec<Technique> = Technique::ALL
                .into_iter()
                .filter(|&t| r == Renderer::Paper || r.ships().contains(&t))
                .collect();
            let mut in_panel_order = want.clone();
            in_panel_order.sort_by_key(|t| t.figure_letter());
            assert_eq!(all, in_panel_order, "{r}");
            assert_eq!(all.len(), r.ships().len(), "{r}");
            let figure = panels_under::<Technique>(r, false, None);
            assert!(
                figure
                    .iter()
                    .all(|t| Technique::FIGURE_1.contains(t) && r.shows(*t))
            );
        }
        assert_eq!(
            panels_under::<Technique>(Renderer::Paper, true, None),
            panels::<Technique>(true, None)
        );
    }
}
