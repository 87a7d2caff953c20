//! HTML building blocks: escaping and tables. Every text that goes into the page passes through
//! [`escape`]; cells are plain text.

/// `s` with `& < > " '` replaced by entities, safe in HTML/XML text and attribute values.
pub fn escape(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&#39;"),
            other => out.push(other),
        }
    }
    out
}

/// Whether a cell is a number (optionally a percentage), to be right-aligned.
fn is_number(cell: &str) -> bool {
    let c = cell.trim();
    let c = c.strip_suffix('%').map(str::trim_end).unwrap_or(c);
    c == "—" || c.parse::<f64>().is_ok()
}

/// A table of plain-text cells with a caption; the first column is a row heading.
#[derive(Debug, Clone, Default)]
pub struct Table {
    pub caption: String,
    pub header: Vec<String>,
    pub rows: Vec<Vec<String>>,
    /// A sentence under the table (sources, definitions), if any.
    pub note: String,
}

impl Table {
    /// A table with `caption` and column `header`.
    pub fn new(caption: impl Into<String>, header: &[&str]) -> Table {
        Table {
            caption: caption.into(),
            header: header.iter().map(|h| h.to_string()).collect(),
            rows: Vec::new(),
            note: String::new(),
        }
    }

    /// Appends a row.
    pub fn row(&mut self, cells: Vec<String>) {
        self.rows.push(cells);
    }

    /// Sets the note under the table.
    pub fn with_note(mut self, note: impl Into<String>) -> Table {
        self.note = note.into();
        self
    }

    /// The table as HTML.
    pub fn to_html(&self) -> String {
        let mut s = String::from("<table>\n");
        s += &format!("<caption>{}</caption>\n<thead><tr>", escape(&self.caption));
        for h in &self.header {
            s += &format!("<th scope=\"col\">{}</th>", escape(h));
        }
        s += "</tr></thead>\n<tbody>\n";
        for row in &self.rows {
            s += "<tr>";
            for (i, cell) in row.iter().enumerate() {
                if i == 0 {
                    s += &format!("<th scope=\"row\">{}</th>", escape(cell));
                } else if is_number(cell) {
                    s += &format!("<td class=\"n\">{}</td>", escape(cell));
                } else {
                    s += &format!("<td>{}</td>", escape(cell));
                }
            }
            s += "</tr>\n";
        }
        s += "</tbody>\n</table>\n";
        if !self.note.is_empty() {
            s += &format!("<p class=\"note\">{}</p>\n", escape(&self.note));
        }
        s
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn escapes_markup() {
        assert_eq!(
            escape(r#"<a href="x">&'</a>"#),
            "&lt;a href=&quot;x&quot;&gt;&amp;&#39;&lt;/a&gt;"
        );
        let mut t = Table::new("c<1>", &["a", "b"]);
        t.row(vec!["<r>".into(), "1 & 2".into()]);
        let html = t.to_html();
        assert!(html.contains("<caption>c&lt;1&gt;</caption>"));
        assert!(html.contains("<th scope=\"row\">&lt;r&gt;</th><td>1 &amp; 2</td>"));
        assert!(is_number("+1.25 %") && is_number("1.976e-1") && !is_number("yes"));
    }
}
