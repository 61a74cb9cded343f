//! The one list of panels that the Figure 1 view, the exported figure and the sphere row all
//! show, in order: Deshmukh & Green 2020's Figure 1 (a)–(e), then the other shipped techniques
//! as (f), (g), … when asked for, then the user's own techniques.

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
        assert_eq!(letters, "abcdefghi");
        let u =
            crate::UserRef::new(crate::UserTechnique::new("mine", "ng_wi", vec![], "").unwrap());
        let with_user = panels(false, [TechniqueRef::from(u)]);
        assert_eq!(ids(with_user).last().map(String::as_str), Some("mine"));
    }
}
